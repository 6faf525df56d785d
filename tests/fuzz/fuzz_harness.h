// fuzz_harness.h: the bodies of the fuzz targets, shared by the libFuzzer entry points
// (tests/fuzz/fuzz_*.cpp) and the Catch2 replay of the saved crash inputs
// (tests/hardening/fuzz_replay_test.cpp).
//
// Each function feeds one input to a parser. The documented exceptions (ConfigError,
// TerrainFileError) are normal outcomes; anything else escapes, and a broken invariant aborts:
// libFuzzer and the replay test both report that as a finding.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

#include "config/config.h"
#include "terrain/terrain_io.h"

namespace hopfuzz {

/// A scratch file in /dev/shm (or /tmp) unique to this process, removed at exit of scope.
struct ScratchFile {
  std::string path;
  explicit ScratchFile(const std::string& name) {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    path = std::string(dir) + "/hopbench-fuzz-" + std::to_string(getpid()) + "-" + name;
  }
  ~ScratchFile() { std::remove(path.c_str()); }
  void write(const char* data, std::size_t size) const {
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(data, static_cast<std::streamsize>(size));
  }
};

/// A broken invariant: print it and abort, so that the fuzzer keeps the input.
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "hopbench fuzz finding: %s\n", what.c_str());
  std::abort();
}

/// The resolved TOML of an accepted config must read back to the same config.
inline void check_round_trip(const hop::Config& c, const char* source) {
  ScratchFile back("roundtrip.toml");
  std::string text = hop::to_toml(c, true);
  back.write(text.data(), text.size());
  hop::Config again;
  try {
    again = hop::load_config(back.path);
  } catch (const hop::ConfigError& e) {
    finding(std::string(source) + ": the resolved config of an accepted input is rejected: " + e.what());
  }
  if (hop::to_toml(again) != hop::to_toml(c))
    finding(std::string(source) + ": the resolved config does not read back to the same config");
}

/// load_config on the input as a TOML file.
inline void fuzz_config_one(const std::uint8_t* data, std::size_t size) {
  ScratchFile f("config.toml");
  f.write(reinterpret_cast<const char*>(data), size);
  hop::Config c;
  try {
    c = hop::load_config(f.path);
  } catch (const hop::ConfigError&) {
    return;  // documented: bad config
  }
  check_round_trip(c, "load_config");
}

/// apply_setting with each line of the input as one KEY=VALUE, on top of the defaults.
inline void fuzz_set_one(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  hop::Config c = hop::default_config();
  std::size_t start = 0;
  try {
    while (start <= text.size()) {
      std::size_t nl = text.find('\n', start);
      std::string line = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
      hop::apply_setting(c, line, "--set");
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
    hop::validate(c, "command line");
  } catch (const hop::ConfigError&) {
    return;  // documented: bad --set
  }
  check_round_trip(c, "apply_setting");
}

/// read_terrain_file on the input; a NUL byte splits it into the segment file and the obstacle file.
inline void fuzz_terrain_one(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  ScratchFile seg("T0000.csv");
  ScratchFile obs("T0000.obstacles.csv");
  std::size_t nul = text.find('\0');
  seg.write(text.data(), nul == std::string::npos ? text.size() : nul);
  if (nul != std::string::npos) obs.write(text.data() + nul + 1, text.size() - nul - 1);
  hop::Terrain t;
  try {
    t = hop::read_terrain_file(seg.path, 0);
  } catch (const hop::TerrainFileError&) {
    return;  // documented: bad terrain file
  }
  // an accepted profile is well formed
  if (t.segments.empty()) finding("read_terrain_file accepted a profile without segments");
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    const hop::Segment& s = t.segments[i];
    if (!(s.x1 > s.x0)) finding("read_terrain_file accepted a segment with x1 <= x0");
    if (s.material.mu_k > s.material.mu_s) finding("read_terrain_file accepted mu_k > mu_s");
    if (!(s.material.stiffness > 0)) finding("read_terrain_file accepted stiffness <= 0");
    if (i > 0 && (s.x0 != t.segments[i - 1].x1 || s.y0 != t.segments[i - 1].y1))
      finding("read_terrain_file accepted a gap between segments");
  }
}

}  // namespace hopfuzz
