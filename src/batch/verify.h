// verify.h: is a batch folder what it claims? Its files checked against manifest.json and the
// journal — `hopbench verify DIR`, and what merge, compare, report and --resume check first.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.h"

namespace hop {

/// What verify_batch found in a batch folder.
struct BatchCheck {
  std::string dir;
  std::vector<std::string> problems;  ///< each names a file and what is wrong with it; none: the batch is what it claims
  std::vector<std::string> notes;     ///< what could not be checked (an older hopbench recorded no file hashes)
  bool has_manifest = false;
  nlohmann::json manifest;            ///< manifest.json when it parses
  int hash_scheme = 0;                ///< of manifest.json (1: an older hopbench's basis, 2: standard FNV-1a)
  bool complete = false;              ///< manifest.json says every run of the shard is in the CSVs
  bool config_differs = false;        ///< config.toml is not the config manifest.json (or the journal) names
  std::string terrain_set_hash;       ///< of the terrain copies, standard FNV-1a (comparable across schemes)
  bool ok() const { return problems.empty(); }
};

/// The FNV-1a basis of a manifest's hash_scheme (util/hash.h).
std::uint64_t hash_basis(int scheme);

/// Checks DIR without writing anything: manifest.json whole and of a batch (or, unfinished, a
/// journal of this format); config.toml the config both name; the terrain copies (terrains.csv,
/// terrains/T*.csv, .obstacles.csv) the terrain set both name; and, when complete, runs.csv,
/// strides.csv and events.csv present with the hashes the manifest recorded.
BatchCheck verify_batch(const std::string& dir);

/// Throws UsageError naming every problem of `c` ("WHO: DIR is not what its manifest.json claims"),
/// with `advice` on the last line; nothing when it has none.
void require_verified(const BatchCheck& c, const std::string& who, const std::string& advice = "");

/// `hopbench verify DIR`: prints what was checked; 0 when DIR is what it claims, else UsageError (2)
/// naming each problem.
int verify_command(const std::string& dir);

/// The terrain-set hash of the terrain copies in DIR (count terrains) from `basis`, or empty with
/// `missing` set to the first file that is not a regular file.
std::string terrain_copies_hash(const std::string& dir, int count, std::uint64_t basis, std::string* missing = nullptr);

/// The config with its terrain files replaced by the batch's copies in DIR (terrains/T####.csv), so a
/// batch made on --terrain-file profiles is read from what it ran on, wherever the originals are now.
Config with_terrain_copies(Config cfg, const std::string& dir);

/// Copies the terrain files (T####.csv and .obstacles.csv) of `count` terrains from one batch folder
/// to another, and terrains.csv.
void copy_terrain_copies(const std::string& from, const std::string& to, int count);

/// After `report` rewrote runs.csv of a verified, complete batch: manifest.json in hash scheme 2 with
/// the config, terrain-set and file hashes of what is in DIR now, and in csv_schema today's layout
/// version of each file family in `rewritten` (the files report writes anew). Nothing when it
/// recorded no file hashes (what was never checked is not vouched for now).
void restamp_manifest(const BatchCheck& c, const Config& cfg, const std::vector<std::string>& rewritten);

/// The distinct (version, git commit) pairs of manifests, as [{"version": .., "git_commit": ..}].
nlohmann::json makers_of(const std::vector<nlohmann::json>& manifests);

}  // namespace hop
