# tests of src/report/: report.html
hopbench_test(report_html_test SOURCES report_html_test.cpp report_bounds_test.cpp report_boundary_test.cpp strobe_svg_test.cpp
              LIBS hopreport)

# the real-browser test: headless chromium renders a sample report (skipped where chromium is absent)
add_executable(report_sample browser/report_sample_main.cpp)
target_include_directories(report_sample PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(report_sample PRIVATE hopbatch hopbench_warnings)
add_test(NAME report_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_browser_test.sh
                 $<TARGET_FILE:report_sample> ${CMAKE_BINARY_DIR}/report-browser)
set_tests_properties(report_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
