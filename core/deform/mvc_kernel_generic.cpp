#define MVC_KERNEL_NAME mvc_evaluate_generic
#include "core/deform/mvc_kernel_impl.inc"
