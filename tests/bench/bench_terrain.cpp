// bench_terrain.cpp: terrain generation and ground queries (Google Benchmark).
#include <benchmark/benchmark.h>

#include "terrain/generator.h"
#include "terrain/geometry.h"

namespace {

/// One whole default-mix terrain (generation, CGAL simplification) per iteration; items = terrains.
void BM_TerrainGenerate(benchmark::State& state) {
  hop::TerrainParams p;
  int i = 0;
  for (auto _ : state) {
    hop::Terrain t = hop::generate_terrain(p, 1, i++);
    benchmark::DoNotOptimize(t.segments.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TerrainGenerate);

/// The same without simplification, to show what CGAL's part costs.
void BM_TerrainGenerateNoSimplify(benchmark::State& state) {
  hop::TerrainParams p;
  p.simplify_tolerance_m = 0;
  int i = 0;
  for (auto _ : state) {
    hop::Terrain t = hop::generate_terrain(p, 1, i++);
    benchmark::DoNotOptimize(t.segments.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TerrainGenerateNoSimplify);

/// Building the exact silhouette (Envelope_2) of an obstacles terrain.
void BM_GroundGeometryBuild(benchmark::State& state) {
  hop::TerrainParams p;
  p.classes = {0, 0, 0, 0, 0, 1};
  hop::Terrain t = hop::generate_terrain(p, 1, 0);
  for (auto _ : state) {
    hop::GroundGeometry g(t);
    benchmark::DoNotOptimize(g.pieces().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GroundGeometryBuild);

/// One height query on the silhouette (what the evaluator does per touchdown).
void BM_GroundGeometryHeight(benchmark::State& state) {
  hop::TerrainParams p;
  p.classes = {0, 0, 1, 0, 0, 0};
  hop::Terrain t = hop::generate_terrain(p, 1, 0);
  hop::GroundGeometry g(t);
  double x = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(g.height_at(x));
    x += 0.37;
    if (x > 100) x -= 100;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GroundGeometryHeight);

}  // namespace
