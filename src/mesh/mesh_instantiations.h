// Mesh<K> for the two kernels the program runs with (thesis appendix A: the double kernel and
// the exact one): instantiated once, in mesh.cpp. Included by the files that name a kernel, so
// that mesh.h itself stays generic.
#pragma once

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/mesh.h"

namespace straightstrip {

extern template class Mesh<DoubleKernel>;
extern template class Mesh<ExactKernel>;

}  // namespace straightstrip
