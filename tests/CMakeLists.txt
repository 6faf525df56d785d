# Catch2 tests, one executable per module, registered with CTest through catch_discover_tests.
include(Catch)

# shared main
add_library(hopbench_catch_main STATIC catch_main.cpp)
target_link_libraries(hopbench_catch_main PUBLIC Catch2::Catch2)

# hopbench_test(NAME SOURCES... LIBS libs... [LABELS labels...])
function(hopbench_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hopbench_catch_main ${T_LIBS} hopbench_warnings)
  target_compile_definitions(${name} PRIVATE
    HOPBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HOPBENCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(T_LABELS)
    catch_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}")
  else()
    catch_discover_tests(${name})
  endif()
endfunction()

# one file per module owner
include(${CMAKE_CURRENT_SOURCE_DIR}/terrain.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/eval.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/hardening.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/report.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/paper.cmake)

if(HOPBENCH_BENCH)
  add_subdirectory(bench)
endif()
