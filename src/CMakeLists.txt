# src/: one library per layer, each linking only the layers below it (docs/architecture.md).
#
#   util     hashing, atomic files, errors, units             (standard library only)
#   control  controller, anti-slip, the per-tick control loop  (standard library only)
#   config   key table, TOML, --set, resolved-config writer    (util, toml++, parameter headers)
#   model    ODE bodies and joints: hopper, feet, contact, terrain collider (ODE, terrain, control)
#   sim      world, run loop, sensors, fall rules, recording    (model, control, eval records)
#   report   report.html and SVG charts from a batch's files   (eval, terrain, config; no ODE, no sim)
#   batch    plan, parallel runs, journal, assembly, manifest, shards, merge, compare, replay
#   app      the hopbench executable: one file per subcommand (the only target that sees CLI11)
#
# cmake/layers.cmake checks at configure time that no source includes a layer it may not see.

function(hopbench_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${L_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${L_PUBLIC} PRIVATE hopbench_warnings ${L_PRIVATE})
endfunction()

hopbench_layer(hopcontrol SOURCES
  control/controller.cpp control/anti_slip.cpp control/control_loop.cpp control/ground_angle.cpp)
hopbench_layer(hopconfig SOURCES
  config/config.cpp config/set_number.cpp config/writer.cpp config/keys_batch.cpp config/keys_terrain.cpp config/keys_hopper.cpp config/keys_eval.cpp
  PUBLIC hoputil hopterrain
  PRIVATE tomlplusplus::tomlplusplus)
hopbench_layer(hopmodel SOURCES
  model/contact.cpp model/terrain_collider.cpp model/hopper_model.cpp model/feet.cpp
  PUBLIC hopterrain hopcontrol PkgConfig::ODE)
hopbench_layer(hopsim SOURCES
  sim/world.cpp sim/run.cpp sim/sensors.cpp sim/falls.cpp sim/simulation.cpp sim/flight_step.cpp
  PUBLIC hopmodel hopcontrol hopeval hoputil)
hopbench_layer(hopreport SOURCES
  report/report_html.cpp report/report_boundary.cpp report/report_css.cpp report/report_data.cpp report/svg_chart.cpp report/strobe_svg.cpp
  PUBLIC hopeval hopterrain hopconfig hoputil
  PRIVATE nlohmann_json::nlohmann_json)
hopbench_layer(hopbatch SOURCES
  batch/plan.cpp batch/runner.cpp batch/progress.cpp batch/batch_files.cpp batch/journal.cpp batch/out_dir.cpp
  batch/strobes.cpp batch/merge.cpp batch/compare.cpp batch/replay.cpp batch/report_command.cpp
  batch/terrain_command.cpp batch/verify.cpp batch/size_check.cpp
  PUBLIC hopsim hopreport hopconfig hopeval hopterrain hoputil OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
target_include_directories(hopbatch PRIVATE ${CMAKE_BINARY_DIR}/generated)

# generated/version.h: version and git commit, refreshed at every build (cmake/version.cmake)
add_custom_target(hopbench_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/version.h -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.h
  COMMENT "" VERBATIM)
add_dependencies(hopbatch hopbench_version)

# the executable: the only target that sees CLI11
add_executable(hopbench
  app/main.cpp app/cli_common.cpp app/cmd_run.cpp app/cmd_terrain.cpp app/cmd_replay.cpp app/cmd_report.cpp
  app/cmd_compare.cpp app/cmd_merge.cpp app/cmd_config.cpp app/cmd_verify.cpp)
target_include_directories(hopbench PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(hopbench hopbench_version)
target_link_libraries(hopbench PRIVATE hopbatch CLI11::CLI11 hopbench_warnings)
set_target_properties(hopbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
