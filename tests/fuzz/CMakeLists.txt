# libFuzzer targets (clang only): configured by tests/fuzz/run_smoke.sh in its own build directory
# with CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined so that the libraries are
# instrumented too. See docs/hardening.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HOPBENCH_FUZZ needs clang (CXX=clang++; Debian: clang libclang-rt-14-dev)")
endif()

# hopbench_fuzzer(NAME SOURCE LIBS...): the shared harness (fuzz_harness.h) reads config and terrain
# files, so every fuzzer sees what config and terrain see
function(hopbench_fuzzer name source)
  add_executable(${name} ${source})
  hopbench_test_view(${name} config terrain)
  target_link_libraries(${name} PRIVATE ${ARGN} hopbench_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

# the config reader alone (hopconfig: no ODE, no CGAL code): the fuzzer sees only the parser
hopbench_fuzzer(fuzz_config fuzz_config.cpp hopconfig)
hopbench_fuzzer(fuzz_set fuzz_set.cpp hopconfig)
hopbench_fuzzer(fuzz_terrain fuzz_terrain.cpp hopterrain)
