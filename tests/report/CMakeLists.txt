# tests of src/report/: report.html
hopbench_test(report_html_test SEES report SOURCES report_html_test.cpp report_health_test.cpp report_bounds_test.cpp report_boundary_test.cpp report_charts_test.cpp strobe_svg_test.cpp
              LIBS hopreport)
