# terrain: the generator and terrain geometry; the only library that includes CGAL.
# CGAL translation units are expensive (20-40 s, >1 GB): keep them few and build them without -g.
add_library(hopterrain
  terrain.cpp
  generator.cpp
  difficulty.cpp
  terrain_io.cpp
  svg.cpp
  # CGAL inside (plain C++ interface in geometry.h)
  geometry.cpp
  simplify.cpp
)
add_library(hopbench::terrain ALIAS hopterrain)
hopbench_layer_view(hopterrain terrain)
target_link_libraries(hopterrain PRIVATE hoputil hopbench_warnings CGAL::CGAL)
set_source_files_properties(geometry.cpp simplify.cpp PROPERTIES COMPILE_OPTIONS "-g0")
