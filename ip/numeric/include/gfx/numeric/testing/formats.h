// SPDX-License-Identifier: Apache-2.0
// The number formats as the IP blocks' tests and Google Benchmarks list
// them: float18, float32 (float), double, each with its config name
// (platform.number_format). Not used by the platform itself.
#pragma once

#include "gfx/numeric/float18.h"

// X(T, NAME) for each format, in that order: X(::gfx::numeric::Float18,
// "float18") X(float, "float32") X(double, "double").
#define GFX_FOR_EACH_FORMAT(X) X(::gfx::numeric::Float18, "float18") X(float, "float32") X(double, "double")

// Registers the Google Benchmark template bm<T> once per format, named
// "bm/NAME" (where <benchmark/benchmark.h> is included).
#define GFX_BENCHMARK_FORMATS(bm)                                             \
  BENCHMARK_TEMPLATE(bm, ::gfx::numeric::Float18)->Name(#bm "/float18");      \
  BENCHMARK_TEMPLATE(bm, float)->Name(#bm "/float32");                        \
  BENCHMARK_TEMPLATE(bm, double)->Name(#bm "/double")
