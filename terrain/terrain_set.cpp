// terrain_set.cpp: `hopbench terrain` — a generated set written to a directory.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

#include "generator.h"
#include "svg.h"
#include "terrain_io.h"

namespace hop {

namespace {

/// Writes `text` to path via path.tmp and a rename, so a file is either whole or absent.
void write_file_atomically(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("error writing " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace

void write_terrain_set(const TerrainParams& p, std::uint64_t seed, int count, const std::string& out_dir, bool svg) {
  std::string dir = out_dir + "/terrains";
  if (::mkdir(dir.c_str(), 0777) != 0) {
    struct stat st;
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) throw std::runtime_error("cannot create " + dir);
  }
  std::string index = terrains_csv_header();
  for (int i = 0; i < count; ++i) {
    Terrain t = generate_terrain(p, seed, i);
    std::string name = terrain_file_name(i);
    std::string base = dir + "/" + name.substr(0, name.size() - 4);
    std::ostringstream seg;
    write_segments_csv(t, seg);
    write_file_atomically(base + ".csv", seg.str());
    if (!t.obstacles.empty()) {
      std::ostringstream ob;
      write_obstacles_csv(t, ob);
      write_file_atomically(base + ".obstacles.csv", ob.str());
    }
    if (svg) write_file_atomically(base + ".svg", terrain_svg(t));
    index += terrains_csv_row(t);
  }
  write_file_atomically(out_dir + "/terrains.csv", index);
}

}  // namespace hop
