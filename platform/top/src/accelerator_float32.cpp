// SPDX-License-Identifier: Apache-2.0
// Accelerator<float>: one translation unit per number format, so the three
// instances compile in parallel.
#include "accelerator_impl.h"
#include "accelerator_observation.h"

template class gfx::top::Accelerator<float>;
