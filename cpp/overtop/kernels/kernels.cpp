#include "kernels/kernels.hpp"

namespace overtop::kernels {

double support_factor(KernelType type) {
  return with_kernel(type, 1.0, [](auto k) { return decltype(k)::shape::support; });
}

const char* kernel_name(KernelType type) {
  return with_kernel(type, 1.0, [](auto k) { return decltype(k)::shape::name; });
}

const char* kernel_reference(KernelType type) {
  return with_kernel(type, 1.0, [](auto k) { return decltype(k)::shape::reference; });
}

}  // namespace overtop::kernels
