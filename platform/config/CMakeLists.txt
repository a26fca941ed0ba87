# SPDX-License-Identifier: Apache-2.0
# YAML platform configs: the key schema, the loader with --set overrides, and
# the effective config dumped as YAML or JSON.
add_library(gfx_config
  src/config.cpp
  src/dump.cpp
  src/input_error.cpp
  src/key_tree.cpp
  src/load_config.cpp
  src/processor_keys.cpp
  src/rules.cpp
  src/yaml_text.cpp
  src/schema.cpp
  src/schema_lookup.cpp)
target_include_directories(gfx_config PUBLIC include)
target_link_libraries(gfx_config
  PUBLIC gfx_numeric glm::glm nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp fmt::fmt)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
