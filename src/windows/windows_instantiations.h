// WindowPropagation<K> for the two kernels the program runs with (thesis 3.2 and appendix A):
// instantiated once, in windows.cpp. Included by the files that name a kernel, so that
// windows.h itself stays generic.
#pragma once

#include "mesh/mesh_instantiations.h"
#include "windows/windows.h"

namespace straightstrip {

extern template class WindowPropagation<DoubleKernel>;
extern template class WindowPropagation<ExactKernel>;

}  // namespace straightstrip
