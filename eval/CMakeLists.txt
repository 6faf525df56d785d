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
  regression_adaptive.cpp
  boundary.cpp
  psi.cpp
  psi_difference.cpp
  boundary_bootstrap.cpp
  schema.cpp
  profile_features.cpp
  subsets.cpp
  csv_subsets.cpp
)
add_library(hopbench::eval ALIAS hopeval)
hopbench_layer_view(hopeval eval)
# its headers take terrain types (evaluate.h: Terrain); util and Eigen are used inside
target_link_libraries(hopeval PUBLIC hopterrain PRIVATE hoputil hopbench_warnings Eigen3::Eigen)
