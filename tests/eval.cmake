# tests of the eval module: chaos metrics, statistics, events and strides, summaries, CSV, compare
hopbench_test(eval_tests
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/eval_chaos_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/eval_stats_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/eval_evaluate_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/eval_summary_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/eval_csv_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/eval_regression_test.cpp
  LIBS hopeval
  LABELS eval)
target_include_directories(eval_tests PRIVATE ${CMAKE_SOURCE_DIR})
