# Catch2 tests, one folder per layer (the folders mirror src/, terrain/ and eval/), registered with
# CTest through catch_discover_tests.
include(Catch)

# shared main
add_library(hopbench_catch_main STATIC catch_main.cpp)
target_link_libraries(hopbench_catch_main PUBLIC Catch2::Catch2)

# hopbench_test(NAME SOURCES... LIBS libs... [LABELS labels...])
function(hopbench_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hopbench_catch_main ${T_LIBS} hopbench_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    HOPBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HOPBENCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(T_LABELS)
    catch_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}")
  else()
    catch_discover_tests(${name})
  endif()
endfunction()

find_package(Python3 COMPONENTS Interpreter)

add_subdirectory(util)
add_subdirectory(terrain)
add_subdirectory(eval)
add_subdirectory(control)
add_subdirectory(config)
add_subdirectory(sim)
add_subdirectory(report)
add_subdirectory(batch)
add_subdirectory(cli)
add_subdirectory(hardening)
add_subdirectory(paper)
add_subdirectory(scripts)
add_subdirectory(slurm)
add_subdirectory(install)

if(HOPBENCH_BENCH)
  add_subdirectory(bench)
endif()

# the layering rules of cmake/layers.cmake hold for the tree and refuse a forbidden include
add_test(NAME "layers: the dependency rules hold and refuse a forbidden include"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${CMAKE_SOURCE_DIR})
