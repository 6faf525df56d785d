# tests of src/batch/ and src/app/: the batch runner and the command line (runs build/hopbench)
hopbench_test(batch_test SEES batch SOURCES batch_test.cpp adaptive_test.cpp difficulties_from_test.cpp boundary_fit_test.cpp terrain_files_test.cpp strobes_test.cpp levels_test.cpp input_test.cpp shard_test.cpp LIBS hopbatch)
add_dependencies(batch_test hopbench)

# the real-browser test of report.html: the sample batch with a strobe picture of a real simulated
# run (so it sees the batch's layers), rendered by headless chromium (skipped where it is absent)
add_executable(report_sample browser/report_sample_main.cpp)
hopbench_test_view(report_sample batch)
target_link_libraries(report_sample PRIVATE hopbatch hopbench_warnings)
add_test(NAME report_browser
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report/browser/report_browser_test.sh
                 $<TARGET_FILE:report_sample> ${CMAKE_BINARY_DIR}/report-browser)
set_tests_properties(report_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
