# SPDX-License-Identifier: Apache-2.0
gfx_add_test(config_test
  SOURCES errors_test.cpp loader_test.cpp configs_test.cpp
  LIBS gfx_config yaml-cpp)
