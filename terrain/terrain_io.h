// terrain_io.h: terrain CSV files (docs/terrain.md) — writing them byte-stably and reading them
// back with a one-line error naming file, line and column. Formats: docs/terrain.md.
#pragma once

#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>

#include "terrain.h"

namespace hop {

/// A malformed terrain file. what() is one line: "FILE:LINE: column 'NAME': what is wrong".
struct TerrainFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// terrains/T0000.csv: header x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping, one row per segment.
void write_segments_csv(const Terrain& t, std::ostream& out);
/// terrains/T0000.obstacles.csv: header x,width,height,vx,travel,mu_s,mu_k,restitution,stiffness,damping.
void write_obstacles_csv(const Terrain& t, std::ostream& out);
/// The largest terrain file (segments or obstacles) read: 64 MiB, beyond any profile the generator
/// writes (10 km of 2 cm segments is about 45 MB); a larger file is refused, not read.
constexpr std::uint64_t kMaxTerrainFileBytes = std::uint64_t{64} << 20;

/// Reads PATH (segments) and, when it exists, PATH minus ".csv" plus ".obstacles.csv". The terrain
/// gets class "file", seed 0 and the given index — except a file a batch wrote (DIR/terrains/TNNNN.csv
/// beside DIR/terrains.csv), which keeps terrain NNNN's class and difficulty from that terrains.csv. Validates everything (also exactly, with CGAL).
/// Each file must be a regular file of at most kMaxTerrainFileBytes. Throws TerrainFileError.
Terrain read_terrain_file(const std::string& path, int index);
/// The obstacle file that belongs to a segment file ("a/T0001.csv" -> "a/T0001.obstacles.csv").
std::string obstacles_path_for(const std::string& segments_path);

/// terrains.csv header (the pinned columns, in order, then difficulty and source), with '\n'.
std::string terrains_csv_header();
/// One terrains.csv line for t, with '\n'. `source`: the name of the file the terrain was read from
/// (`--terrain-file`), empty for a generated terrain; written as terrain_source_cell(source).
std::string terrains_csv_row(const Terrain& t, const std::string& source = "");
/// The source cell of a file path: the path as given, with commas, quotes and control characters
/// replaced (';', '\'', ' ') so that the cell needs no quoting.
std::string terrain_source_cell(const std::string& path);
/// A terrains.csv header or row without its last column (source): the bytes the terrain-set hash
/// covers, so that the same terrains read from another path, or written before the source column
/// (schema 2), have the same hash.
std::string terrains_csv_without_source(const std::string& line);
/// "T0000.csv" for index 0.
std::string terrain_file_name(int index);

/// Summary statistics of a profile (the terrains.csv columns).
struct TerrainStats {
  double length_m = 0;
  double mean_slope_deg = 0;  ///< length-weighted mean of |slope|
  double max_slope_deg = 0;   ///< largest |slope| of any segment
  double roughness_m = 0;     ///< RMS of y minus its 2 m moving average, sampled every 0.05 m
  double mu_s_min = 0, mu_s_max = 0, restitution_max = 0;
  int obstacles = 0;
};
TerrainStats terrain_stats(const Terrain& t);

}  // namespace hop
