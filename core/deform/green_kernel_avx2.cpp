#define GREEN_KERNEL_NAME green_evaluate_avx2
#include "core/deform/green_kernel_impl.inc"
