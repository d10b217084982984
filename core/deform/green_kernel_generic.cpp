#define GREEN_KERNEL_NAME green_evaluate_generic
#include "core/deform/green_kernel_impl.inc"
