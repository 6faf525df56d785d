# Catch2 tests, one folder per layer (the folders mirror src/, terrain/ and eval/), registered with
# CTest through catch_discover_tests.
include(Catch)

# shared main
add_library(hopbench_catch_main STATIC catch_main.cpp)
target_link_libraries(hopbench_catch_main PUBLIC Catch2::Catch2)

# hopbench_test(NAME SEES layers... SOURCES... LIBS libs... [LABELS labels...]): a test folder sees
# what its layer sees (cmake/layers.cmake) and the test helpers; the folders that drive the whole
# executable (cli, hardening) see what the app sees
function(hopbench_test name)
  cmake_parse_arguments(T "" "" "SEES;SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_SEES)
    message(FATAL_ERROR "hopbench_test(${name}): name the layer whose view the test has (SEES layer)")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hopbench_catch_main ${T_LIBS} hopbench_warnings)
  hopbench_test_view(${name} ${T_SEES})
  target_compile_definitions(${name} PRIVATE
    HOPBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HOPBENCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(T_LABELS)
    catch_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}")
  else()
    catch_discover_tests(${name})
  endif()
endfunction()

find_package(Python3 COMPONENTS Interpreter)
hopbench_require(Python3_Interpreter_FOUND python3 "Python 3 (the paper, scripts and install tests)")

add_subdirectory(util)
add_subdirectory(terrain)
add_subdirectory(eval)
add_subdirectory(control)
add_subdirectory(config)
add_subdirectory(sim)
add_subdirectory(report)
add_subdirectory(batch)
add_subdirectory(tune)
add_subdirectory(cli)
add_subdirectory(hardening)
add_subdirectory(paper)
add_subdirectory(scripts)
add_subdirectory(slurm)
add_subdirectory(install)

if(HOPBENCH_BENCH)
  add_subdirectory(bench)
endif()

# one probe per layer, built only by layers_test.sh: a source that it writes, compiled with exactly
# the include roots the layer's own sources get
foreach(layer IN LISTS HOPBENCH_LAYERS)
  set(_probe ${CMAKE_CURRENT_BINARY_DIR}/layer-probes/${layer}.cpp)
  if(NOT EXISTS ${_probe})
    file(WRITE ${_probe} "// written by tests/layers_test.sh\n")
  endif()
  add_library(hopbench_layer_probe_${layer} OBJECT EXCLUDE_FROM_ALL ${_probe})
  hopbench_layer_view(hopbench_layer_probe_${layer} ${layer})
endforeach()
# the layer table of cmake/layers.cmake holds for the tree; the source check refuses each planted
# way round it and the compiler refuses a forbidden include in every layer
add_test(NAME "layers: the source check and the compiler refuse a forbidden include in every layer"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# it builds the probes in this build tree: never at the same time as another test that builds or
# packs it (RESOURCE_LOCK build_tree, also on the install tests)
set_tests_properties("layers: the source check and the compiler refuse a forbidden include in every layer"
                     PROPERTIES TIMEOUT 300 RESOURCE_LOCK build_tree)
