# SPDX-License-Identifier: Apache-2.0
gfx_add_test(log_test SYSTEMC SOURCES log_test.cpp LIBS gfx_log PkgConfig::SYSTEMC)
