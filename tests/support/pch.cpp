// SPDX-License-Identifier: Apache-2.0
// The source of target gfx_test_pch, which owns the precompiled GoogleTest
// and GoogleMock header the test executables reuse (tests/support/
// CMakeLists.txt). It compiles to nothing: the header is the point.
