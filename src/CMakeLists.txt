# hopcore: config, hopper model, controller, simulation and batch runner (no CLI library here).
add_library(hopcore
  # --- config (key table, TOML) ---
  config.cpp
  config_keys_batch.cpp
  config_keys_terrain.cpp
  config_keys_hopper.cpp
  config_keys_eval.cpp
  # --- simulation (ODE hopper, controller, feet) ---
  controller.cpp
  anti_slip.cpp
  contact.cpp
  terrain_collider.cpp
  hopper_model.cpp
  feet.cpp
  simulation.cpp
  trace.cpp
  # --- batch runner ---
  output.cpp
  batch.cpp
  commands.cpp
  # --- report ---
  svg_chart.cpp
  report_html.cpp
  report_strobe.cpp
)
add_library(hopbench::core ALIAS hopcore)
target_include_directories(hopcore PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(hopcore
  PUBLIC hopterrain hopeval PkgConfig::ODE Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE hopbench_warnings tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

# generated/version.h: version and git commit, refreshed at every build (cmake/version.cmake)
add_custom_target(hopbench_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/version.h -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.h
  COMMENT "" VERBATIM)
add_dependencies(hopcore hopbench_version)

# the executable: the only target that sees CLI11
add_executable(hopbench
  main.cpp
)
target_include_directories(hopbench PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(hopbench hopbench_version)
target_link_libraries(hopbench PRIVATE hopcore CLI11::CLI11 nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus hopbench_warnings)
set_target_properties(hopbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
