# tests of eval/: chaos metrics, statistics, events and strides, summaries, CSV, compare, model health,
# failure boundaries
hopbench_test(eval_tests SEES eval
  SOURCES psi_test.cpp chaos_test.cpp stats_test.cpp evaluate_test.cpp summary_test.cpp csv_test.cpp regression_test.cpp
          health_test.cpp cone_test.cpp boundary_test.cpp csv_input_test.cpp compare_pairs_test.cpp output_files_test.cpp
          subsets_test.cpp
          regression_adaptive_test.cpp psi_difference_test.cpp
  LIBS hopeval
  LABELS eval)
