# SPDX-License-Identifier: Apache-2.0
gfx_add_test(zbt_storage_test SOURCES zbt_storage_test.cpp LIBS gfx_zbt_core)
gfx_add_test(zbt_arbiter_test SOURCES zbt_arbiter_test.cpp LIBS gfx_zbt_core)
# The Zbt module's port functions are called with explicit times; no
# simulation is started, so several tests may build modules in one process.
gfx_add_test(zbt_module_test SYSTEMC SOURCES zbt_module_test.cpp LIBS gfx_zbt)
