# src/: one library per layer, each linking only the layers below it (docs/architecture.md).
#
#   util     hashing, atomic files, errors, units, held signals (standard library and POSIX)
#   control  controller, anti-slip, the per-tick control loop  (standard library only)
#   config   key table, TOML, --set, resolved-config writer    (util, toml++, parameter headers)
#   model    ODE bodies and joints: hopper, feet, contact, terrain collider (ODE, terrain, control)
#   sim      world, run loop, sensors, fall rules, recording    (model, control, eval records)
#   report   report.html and SVG charts from a batch's files   (eval, terrain, config; no ODE, no sim)
#   batch    plan, parallel runs, journal, assembly, manifest, shards, merge, compare, replay
#   tune     hopbench tune: NLopt or CMA-ES over candidates, each an ordinary batch (batch, report, NLopt, Eigen)
#   app      the hopbench executable: one file per subcommand (the only target that sees CLI11)
#
# cmake/layers.cmake holds the table of which layer may see which. It checks every include at
# configure time, and hopbench_layer_view gives each target the include roots of its own layer and
# of the layers it may see: the libraries export no include directories, so a forbidden include does
# not compile. Links are PUBLIC where a library's headers take the other library's types, PRIVATE
# where it only calls it.

# hopbench_layer(TARGET LAYER SOURCES... [PUBLIC libs...] [PRIVATE libs...])
function(hopbench_layer name layer)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${L_SOURCES})
  hopbench_layer_view(${name} ${layer})
  target_link_libraries(${name} PUBLIC ${L_PUBLIC} PRIVATE hopbench_warnings ${L_PRIVATE})
endfunction()

hopbench_layer(hopcontrol control SOURCES
  control/controller.cpp control/anti_slip.cpp control/control_loop.cpp control/ground_angle.cpp)
hopbench_layer(hopconfig config SOURCES
  config/config.cpp config/key_table.cpp config/set_number.cpp config/writer.cpp config/keys_batch.cpp config/keys_terrain.cpp config/keys_hopper.cpp config/keys_eval.cpp config/renamed_keys.cpp config/keys_tune.cpp
  PRIVATE hoputil tomlplusplus::tomlplusplus)
# ODE stays PUBLIC here: model's headers (contact.h, feet.h, hopper_model.h, terrain_collider.h)
# declare ODE handles (dBodyID, dGeomID, dJointID, dWorldID), so a user of them compiles and links
# ODE too. sim, its only user, links model PRIVATE: ODE goes no further up.
hopbench_layer(hopmodel model SOURCES
  model/contact.cpp model/terrain_collider.cpp model/hopper_model.cpp model/feet.cpp
  PUBLIC hopterrain PkgConfig::ODE
  PRIVATE hopcontrol)
hopbench_layer(hopsim sim SOURCES
  sim/world.cpp sim/run.cpp sim/sensors.cpp sim/record.cpp sim/falls.cpp sim/simulation.cpp sim/flight_step.cpp
  PUBLIC hopeval hopterrain
  PRIVATE hopmodel hopcontrol hoputil PkgConfig::ODE)
hopbench_layer(hopreport report SOURCES
  report/report_html.cpp report/report_parts.cpp report/report_runs.cpp report/report_health.cpp report/report_boundary.cpp report/report_css.cpp report/report_data.cpp report/svg_chart.cpp report/strobe_svg.cpp report/report_tune.cpp
  PUBLIC hopeval hopterrain
  PRIVATE hopconfig hoputil nlohmann_json::nlohmann_json)
hopbench_layer(hopbatch batch SOURCES
  batch/plan.cpp batch/adaptive.cpp batch/adaptive_shards.cpp batch/runner.cpp batch/run_summary.cpp batch/progress.cpp batch/batch_files.cpp batch/journal.cpp batch/out_dir.cpp
  batch/strobes.cpp batch/merge.cpp batch/compare.cpp batch/replay.cpp batch/report_command.cpp
  batch/terrain_command.cpp batch/verify.cpp batch/size_check.cpp
  batch/subsets_command.cpp
  PUBLIC hopsim hopreport hopconfig hopeval hopterrain hoputil
  PRIVATE OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)

# tune: `hopbench tune`, every candidate an ordinary batch; NLopt's C++ header is its own; CMA-ES on Eigen
hopbench_layer(hoptune tune SOURCES
  tune/optimizer.cpp tune/cmaes.cpp tune/evaluation.cpp tune/tune.cpp tune/tiebreak.cpp
  PUBLIC hopbatch Eigen3::Eigen
  PRIVATE PkgConfig::NLOPT OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)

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
  app/cmd_compare.cpp app/cmd_merge.cpp app/cmd_config.cpp app/cmd_chaos.cpp app/cmd_verify.cpp app/cmd_tune.cpp
  app/cmd_subsets.cpp)
hopbench_layer_view(hopbench app)
add_dependencies(hopbench hopbench_version)
target_link_libraries(hopbench PRIVATE hopbatch hoptune CLI11::CLI11 hopbench_warnings)
set_target_properties(hopbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
