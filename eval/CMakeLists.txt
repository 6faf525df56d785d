# eval: pure functions over recorded runs — events, strides, chaos, statistics, reports.
add_library(hopeval
  record.cpp
  trace.cpp
  chaos.cpp
  stats.cpp
  csv.cpp
  csv_boundary.cpp
  evaluate.cpp
  summary.cpp
  regression.cpp
  boundary.cpp
  boundary_bootstrap.cpp
  schema.cpp
)
add_library(hopbench::eval ALIAS hopeval)
target_include_directories(hopeval PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(hopeval PUBLIC hopterrain hoputil PRIVATE hopbench_warnings Eigen3::Eigen)
