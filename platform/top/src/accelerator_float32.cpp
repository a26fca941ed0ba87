// Accelerator<float>: one translation unit per number format, so the three
// instances compile in parallel.
#include "gfx/top/accelerator_impl.h"

template class gfx::top::Accelerator<float>;
