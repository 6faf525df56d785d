# hardening: fuzz replay, bad-input table, kill and fault tests (docs/hardening.md)
hopbench_test(hardening_fuzz_replay_test SEES app SOURCES fuzz_replay_test.cpp LIBS hopbatch LABELS hardening)
hopbench_test(hardening_bad_input_test SEES app SOURCES bad_input_test.cpp LIBS LABELS hardening)
add_dependencies(hardening_bad_input_test hopbench)
hopbench_test(hardening_kill_test SEES app SOURCES kill_test.cpp LIBS LABELS kill)
add_dependencies(hardening_kill_test hopbench)
hopbench_test(hardening_sim_fault_test SEES app SOURCES sim_fault_test.cpp LIBS LABELS hardening)
add_dependencies(hardening_sim_fault_test hopbench)
# fuzz smoke: its own clang build directory (libFuzzer), 30 s per target after replaying the saved
# crash inputs; label fuzz. Needs clang and libclang-rt-14-dev (scripts/setup installs them).
add_test(NAME fuzz_smoke COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/run_smoke.sh 30 ${CMAKE_BINARY_DIR}/fuzz-clang)
# about 800 s in CI (mostly the instrumented clang build; 3 x 30 s of fuzzing), and past 1 800 s on a
# machine loaded about 5x by other work: the limit is for a hang, not for a slow machine
set_tests_properties(fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 4800 ENVIRONMENT HOPBENCH_FUZZ_JOBS=2)
# never destroy a user's files — resume, lock, merge checks, signals in the report (docs/hardening.md)
hopbench_test(hardening_files_test SEES app SOURCES files_test.cpp LIBS hopbatch LABELS hardening)
add_dependencies(hardening_files_test hopbench)
# integrity across files: hopbench verify, and what merge, compare, report and --resume check first
hopbench_test(hardening_integrity_test SEES batch SOURCES integrity_test.cpp LIBS hopbatch LABELS hardening)
add_dependencies(hardening_integrity_test hopbench)
