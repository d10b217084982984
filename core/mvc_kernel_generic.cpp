#define MVC_KERNEL_NAME mvc_evaluate_generic
#include "mvc_kernel_impl.inc"
