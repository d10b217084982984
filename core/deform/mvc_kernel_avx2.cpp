#define MVC_KERNEL_NAME mvc_evaluate_avx2
#include "core/deform/mvc_kernel_impl.inc"
