# Google Benchmark micro-benchmarks (never run as timed tests): build/tests/bench/hopbench_bench
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "hopbench: Google Benchmark not found: install the Debian package 'libbenchmark-dev'")
endif()
add_executable(hopbench_bench
  bench_main.cpp
  bench_parallel.cpp
  bench_eval.cpp
  bench_terrain.cpp
  bench_sim.cpp
)
# the benchmarks measure the whole harness and bare ODE stepping of the model: they see the batch's
# layers and the simulator's inside (sim/world.h and sim/run.h, with model and control)
hopbench_test_view(hopbench_bench batch sim)
target_link_libraries(hopbench_bench PRIVATE hopbatch hopsim hopmodel OpenMP::OpenMP_CXX benchmark::benchmark hopbench_warnings)

# hopbench_power DIR: what a batch like DIR can detect (docs/evaluation.md, "Power of the nightly batch")
add_executable(hopbench_power power_study.cpp)
hopbench_test_view(hopbench_power eval)
target_link_libraries(hopbench_power PRIVATE hopeval hopbench_warnings)
# hopbench_psi_power DIR: power per CPU second of the grid and adaptive samplers on the model of a grid
# batch (docs/evaluation.md, "Adaptive sampling")
add_executable(hopbench_psi_power psi_power.cpp)
hopbench_test_view(hopbench_psi_power eval)
target_link_libraries(hopbench_psi_power PRIVATE hopeval hopbench_warnings)
add_test(NAME "psi power: both samplers' power, false alarms and power per CPU second on a batch's model, a missing batch refused"
         COMMAND bash -c "d=$(mktemp -d) && trap 'rm -rf $d' EXIT && cp ${CMAKE_SOURCE_DIR}/tests/data/nightly/runs.csv $d/ && echo '{\"cpu_seconds\": 54.0}' > $d/manifest.json && out=$(\"$<TARGET_FILE:hopbench_psi_power>\" $d 2 0.3) && echo \"$out\" && echo \"$out\" | awk -F, 'NR==1 && $12==\"power_per_cpu_s\" {h=1} $1==\"grid\" && $5>0 && $12>0 {g=1} $1==\"adaptive\" && $5>0 && $11>0 {a=1} END {exit !(h && g && a)}' && { \"$<TARGET_FILE:hopbench_psi_power>\" $d/nosuch 2>/dev/null; test $? -eq 2; }")
set_tests_properties("psi power: both samplers' power, false alarms and power per CPU second on a batch's model, a missing batch refused"
                     PROPERTIES LABELS eval)
add_test(NAME "psi power verdict: compare's verdicts in each sampler's readings and of a replayed design under the null and a shift, a bad REDRAW refused"
         COMMAND bash -c "d=$(mktemp -d) && trap 'rm -rf $d' EXIT && cp ${CMAKE_SOURCE_DIR}/tests/data/nightly/runs.csv $d/ && echo '{\"cpu_seconds\": 54.0}' > $d/manifest.json && out=$(\"$<TARGET_FILE:hopbench_psi_power>\" $d 3 0.3 12 verdict 0.65) && echo \"$out\" && echo \"$out\" | awk -F, 'NR==1 && $16==\"power_per_cpu_s\" {h=1} $1==\"grid\" && $2==\"logistic\" && $5==0.65 && $7==120 && $14==1 {l=1} $1==\"grid\" && $2==\"posterior\" && $7==120 && $14==1 {p=1} $1==\"adaptive\" && $2==\"adaptive\" && $7<120 && $14>0 && $16>0 {a=1} $1==\"replayed\" && $7==120 && $8==120 && $14==1 {r=1} END {exit !(h && l && p && a && r)}' && { \"$<TARGET_FILE:hopbench_psi_power>\" $d 3 0.3 12 verdict 0 2>/dev/null; test $? -eq 2; } && { \"$<TARGET_FILE:hopbench_psi_power>\" $d 3 0.3 12 verdicts 2>/dev/null; test $? -eq 2; }")
set_tests_properties("psi power verdict: compare's verdicts in each sampler's readings and of a replayed design under the null and a shift, a bad REDRAW refused"
                     PROPERTIES LABELS eval)
# hopbench_chaos_null [M] [--strides N,...] [DIR VARIANT]: the chaos test's self-consistency, false
# alarms on linear nulls and power on chaotic maps (docs/evaluation.md, "The chaos test")
add_executable(hopbench_chaos_null chaos_null.cpp)
hopbench_test_view(hopbench_chaos_null eval)
target_link_libraries(hopbench_chaos_null PRIVATE hopeval hopbench_warnings)
add_test(NAME "chaos null: the benchmark reports self-consistency, false alarms and power, and a batch's own strides"
         COMMAND bash -c "d=$(mktemp -d) && trap 'rm -rf $d' EXIT && \"$<TARGET_FILE:hopbench>\" run --terrains 2 --feet A --duration 60 --set batch.levels=0 --progress never --out $d/b >/dev/null && out=$(\"$<TARGET_FILE:hopbench_chaos_null>\" 2 --strides 100 $d/b base) && echo \"$out\" && echo \"$out\" | grep -q '^self,white,100,2,' && echo \"$out\" | grep -q '^null,exp-AR(1) 0.7,100,2,' && echo \"$out\" | grep -q '^power,Henon,100,2,' && echo \"$out\" | grep -q '^batch_self,base,' && { \"$<TARGET_FILE:hopbench_chaos_null>\" 0 $d/b nosuchvariant 2>/dev/null; test $? -eq 2; } && { \"$<TARGET_FILE:hopbench_chaos_null>\" 0 $d/nosuchdir base 2>/dev/null; test $? -eq 2; }")
set_tests_properties("chaos null: the benchmark reports self-consistency, false alarms and power, and a batch's own strides"
                     PROPERTIES LABELS eval)
# the default batch's own model (tests/data/nightly/runs.csv, `hopbench run` at seed 1): compare's
# false-alarm rate under no change is at most alpha, and a 0.2 shift of every boundary is caught
add_test(NAME "power: the default batch's false-alarm rate is at most alpha and it sees a 0.2 boundary shift"
         COMMAND bash -c "out=$(\"$<TARGET_FILE:hopbench_power>\" ${CMAKE_SOURCE_DIR}/tests/data/nightly 100) && echo \"$out\" && echo \"$out\" | awk '$1==\"null\" {n=$5} $1==\"d50\" && $2==\"-0.20\" {p=$6} END {exit !(n != \"\" && n <= 0.05 && p >= 0.8)}'")
set_tests_properties("power: the default batch's false-alarm rate is at most alpha and it sees a 0.2 boundary shift"
                     PROPERTIES LABELS eval)
# the same with the d50 rule read by the posterior (batch.boundary_fit = posterior, the d50 rows one
# Holm family): its false alarms stay at alpha, and it sees a 0.1 shift more often than the
# logistic fit's rule (0.27 of the trials on this model)
add_test(NAME "power: with posterior d50 the false-alarm rate is at most alpha and a 0.1 shift is seen in 40 %"
         COMMAND bash -c "out=$(\"$<TARGET_FILE:hopbench_power>\" ${CMAKE_SOURCE_DIR}/tests/data/nightly 100 posterior) && echo \"$out\" && echo \"$out\" | grep -q 'd50 by the posterior fit' && echo \"$out\" | awk '$1==\"null\" {n=$5} $1==\"d50\" && $2==\"-0.10\" {p=$6} END {exit !(n != \"\" && n <= 0.05 && p >= 0.4)}'")
set_tests_properties("power: with posterior d50 the false-alarm rate is at most alpha and a 0.1 shift is seen in 40 %"
                     PROPERTIES LABELS eval)
