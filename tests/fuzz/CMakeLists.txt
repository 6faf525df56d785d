# libFuzzer targets (clang only): configured by tests/fuzz/run_smoke.sh in its own build directory
# with CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined so that the libraries are
# instrumented too. See docs/hardening.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HOPBENCH_FUZZ needs clang (CXX=clang++; Debian: clang libclang-rt-14-dev)")
endif()

# hopbench_fuzzer(NAME SOURCE LIBS...)
function(hopbench_fuzzer name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} hopbench_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

# the config reader alone (no ODE, no CGAL): quick to build, and the fuzzer sees only the parser
add_library(hopbench_fuzz_config STATIC
  ${CMAKE_SOURCE_DIR}/src/config.cpp
  ${CMAKE_SOURCE_DIR}/src/config_keys_batch.cpp
  ${CMAKE_SOURCE_DIR}/src/config_keys_terrain.cpp
  ${CMAKE_SOURCE_DIR}/src/config_keys_hopper.cpp
  ${CMAKE_SOURCE_DIR}/src/config_keys_eval.cpp
  ${CMAKE_SOURCE_DIR}/src/output.cpp)  # config_hash uses its FNV-1a
target_include_directories(hopbench_fuzz_config PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hopbench_fuzz_config PRIVATE tomlplusplus::tomlplusplus hopbench_warnings)

hopbench_fuzzer(fuzz_config fuzz_config.cpp hopbench_fuzz_config)
hopbench_fuzzer(fuzz_set fuzz_set.cpp hopbench_fuzz_config)
hopbench_fuzzer(fuzz_terrain fuzz_terrain.cpp hopterrain)
