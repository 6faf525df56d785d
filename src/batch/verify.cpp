// verify.cpp: a batch's files checked against its manifest.json and journal (`hopbench verify`).
//
// What vouches for what: manifest.json names the config (config_hash of config.toml), the terrain set
// (terrain_set_hash of terrains.csv and terrains/) and, once complete, the bytes of runs.csv,
// strides.csv and events.csv ("files"); the journal's head names the config and its @terrains record
// the terrain set of an unfinished batch. Hashes are FNV-1a from the basis of the manifest's
// hash_scheme (util/hash.h); the journal is always this hopbench's format.
#include "batch/verify.h"

#include <cstdio>
#include <sstream>

#include "batch/batch_files.h"
#include "batch/output.h"
#include "eval/schema.h"
#include "terrain/terrain_io.h"
#include "util/files.h"
#include "util/hash.h"

namespace hop {

namespace {

const char* const kRunFiles[] = {"runs.csv", "strides.csv", "events.csv"};

int terrain_count(const Config& cfg) {
  return cfg.batch.terrain_files.empty() ? cfg.batch.terrains : static_cast<int>(cfg.batch.terrain_files.size());
}

std::string copy_base(const std::string& dir, int i) {
  const std::string name = terrain_file_name(i);
  return dir + "/terrains/" + name.substr(0, name.size() - 4);
}

// manifest.json: whole, and a batch's
void check_manifest(BatchCheck& c) {
  const std::string path = c.dir + "/manifest.json";
  const PathKind k = path_kind(path);
  if (k == PathKind::missing) return;
  if (k != PathKind::regular) {
    c.problems.push_back(path + ": a " + path_kind_name(k) + ", not a file");
    return;
  }
  c.manifest = nlohmann::json::parse(read_file_nofollow(path), nullptr, false);
  if (c.manifest.is_discarded() || !c.manifest.is_object()) {
    c.problems.push_back(path + ": not valid JSON (truncated or edited?)");
    c.manifest = nlohmann::json();
    return;
  }
  for (const char* key : {"config_hash", "terrain_set_hash", "shard", "complete"})
    if (!c.manifest.contains(key)) {
      c.problems.push_back(path + ": key '" + key + "' missing");
      c.manifest = nlohmann::json();
      return;
    }
  c.has_manifest = true;
  c.hash_scheme = c.manifest.value("hash_scheme", 1);
  if (c.hash_scheme < 1 || c.hash_scheme > kHashScheme)
    c.problems.push_back(path + ": hash_scheme " + std::to_string(c.hash_scheme) + " (this hopbench knows 1.." +
                         std::to_string(kHashScheme) + "): made by a newer hopbench; verify it with that one");
  const nlohmann::json& done = c.manifest["complete"];
  c.complete = done.is_boolean() && done.get<bool>();
}

// the recorded hash `want` of `what` against `now`
bool expect(BatchCheck& c, const nlohmann::json& want, const std::string& now, const std::string& what,
            const std::string& where) {
  if (want.is_string() && want.get<std::string>() == now) return true;
  c.problems.push_back(what + " is not the one " + where + " names (" + (want.is_string() ? want.get<std::string>() : "?") +
                       ", now " + now + ")");
  return false;
}

// runs.csv, strides.csv, events.csv against "files"
void check_run_files(BatchCheck& c) {
  const nlohmann::json files = c.manifest.value("files", nlohmann::json());
  if (!files.is_object()) {
    c.notes.push_back(c.dir + "/manifest.json records no file hashes (an older hopbench): runs.csv, strides.csv and "
                      "events.csv are not checked");
    return;
  }
  for (const char* name : kRunFiles) {
    const std::string path = c.dir + "/" + name;
    const PathKind k = path_kind(path);
    if (k != PathKind::regular) {
      c.problems.push_back(path + ": " + (k == PathKind::missing ? "missing" : "a " + path_kind_name(k) + ", not a file"));
      continue;
    }
    const nlohmann::json want = files.value(name, nlohmann::json());
    if (!want.is_string() || fnv1a_hex(read_file_nofollow(path), hash_basis(c.hash_scheme)) != want.get<std::string>())
      c.problems.push_back(path + " has changed since the batch finished (its FNV-1a is not the one manifest.json "
                           "records)");
  }
}

// the terrain copies against the manifest's and the journal's terrain-set hash
void check_terrains(BatchCheck& c, int count, const JournalHead& journal) {
  std::string missing;
  const std::string standard = terrain_copies_hash(c.dir, count, kFnvOffset, &missing);
  if (!missing.empty()) {
    if (c.complete || !journal.terrain_set_hash.empty()) c.problems.push_back(missing + ": missing");
    return;
  }
  c.terrain_set_hash = standard;
  const std::string what = c.dir + "/terrains.csv and terrains/ (the terrain copies)";
  if (c.has_manifest) {
    const std::string now = c.hash_scheme >= 2 ? standard : terrain_copies_hash(c.dir, count, hash_basis(c.hash_scheme));
    expect(c, c.manifest["terrain_set_hash"], now, what, "manifest.json");
  }
  if (!journal.terrain_set_hash.empty())
    expect(c, journal.terrain_set_hash, standard, what, "journal.log");
}

}  // namespace

std::uint64_t hash_basis(int scheme) { return scheme >= 2 ? kFnvOffset : kSeedBasis; }

std::string terrain_copies_hash(const std::string& dir, int count, std::uint64_t basis, std::string* missing) {
  TerrainSetHash h(basis);
  const std::string table_path = dir + "/terrains.csv";
  std::string absent;
  if (path_kind(table_path) != PathKind::regular) absent = table_path;
  std::ostringstream none;
  write_obstacles_csv(Terrain{}, none);
  for (int i = 0; i < count && absent.empty(); ++i) {
    const std::string base = copy_base(dir, i);
    if (path_kind(base + ".csv") != PathKind::regular) {
      absent = base + ".csv";
      break;
    }
    const bool obstacles = path_kind(base + ".obstacles.csv") == PathKind::regular;
    h.add(read_file_nofollow(base + ".csv"), obstacles ? read_file_nofollow(base + ".obstacles.csv") : none.str());
  }
  if (!absent.empty()) {
    if (missing) *missing = absent;
    return "";
  }
  // terrains.csv without its source column, line by line
  const std::string table = read_file_nofollow(table_path);
  std::string hashed;
  for (std::size_t pos = 0; pos < table.size();) {
    const std::size_t nl = table.find('\n', pos);
    const std::size_t end = nl == std::string::npos ? table.size() : nl + 1;
    hashed += terrains_csv_without_source(table.substr(pos, end - pos));
    pos = end;
  }
  return h.finish(hashed);
}

BatchCheck verify_batch(const std::string& dir) {
  BatchCheck c;
  c.dir = dir;
  if (!is_directory(dir)) {
    c.problems.push_back(dir + ": not a folder");
    return c;
  }
  check_manifest(c);
  const std::string journal_path = dir + "/journal.log";
  const JournalHead journal = read_journal_head(journal_path);
  if (journal.version != 0 && journal.version < kJournalVersion)
    c.problems.push_back(journal_path + ": made by an older hopbench (journal format " + std::to_string(journal.version) +
                         ", this one writes " + std::to_string(kJournalVersion) +
                         "): it cannot be resumed; start the batch over with --force");
  else if (journal.version > kJournalVersion)
    c.problems.push_back(journal_path + ": journal format " + std::to_string(journal.version) +
                         ": made by a newer hopbench; verify it with that one");
  if (!c.has_manifest && journal.version != kJournalVersion) {
    if (c.problems.empty())
      c.problems.push_back(dir + ": not a hopbench batch (neither manifest.json nor journal.log)");
    return c;
  }
  if (c.has_manifest && !c.complete && journal.version == 0)
    c.problems.push_back(dir + "/manifest.json says the batch is unfinished, and its journal.log is missing: its "
                         "finished runs are lost; start the batch over with --force");
  if (c.has_manifest && journal.version == kJournalVersion && c.manifest["shard"] != journal.shard)
    c.problems.push_back(journal_path + ": shard " + journal.shard + ", manifest.json: " + c.manifest["shard"].dump());
  Config cfg;
  try {
    cfg = load_dir_config(dir);
  } catch (const UsageError& e) {
    c.problems.push_back(e.what());
    return c;
  }
  const std::string config_what = dir + "/config.toml";
  if (c.has_manifest && !expect(c, c.manifest["config_hash"], config_hash(cfg, hash_basis(c.hash_scheme)),
                                 config_what, "manifest.json"))
    c.config_differs = true;
  if (journal.version == kJournalVersion && !expect(c, journal.config_hash, config_hash(cfg), config_what, "journal.log"))
    c.config_differs = true;
  check_terrains(c, terrain_count(cfg), journal);
  if (c.complete) check_run_files(c);
  return c;
}

void require_verified(const BatchCheck& c, const std::string& who, const std::string& advice) {
  if (c.ok()) return;
  std::string msg = who + ": " + c.dir + " is not what its manifest.json claims (" + std::to_string(c.problems.size()) +
                    (c.problems.size() == 1 ? " problem" : " problems") + "):";
  for (const std::string& p : c.problems) msg += "\n  " + p;
  if (!advice.empty()) msg += "\n" + advice;
  throw UsageError(msg);
}

int verify_command(const std::string& dir) {
  const BatchCheck c = verify_batch(dir);
  require_verified(c, "verify");
  for (const std::string& n : c.notes) std::printf("hopbench: note: %s\n", n.c_str());
  std::string what = c.complete ? "complete; config.toml, the terrain copies, runs.csv, strides.csv and events.csv "
                                  "match manifest.json"
                                : "unfinished; config.toml and the terrain copies match its journal";
  std::printf("hopbench: %s is what it claims: %s (hash scheme %d, terrain set %s)\n", dir.c_str(), what.c_str(),
              c.has_manifest ? c.hash_scheme : kHashScheme, c.terrain_set_hash.empty() ? "not written yet" : c.terrain_set_hash.c_str());
  return 0;
}

Config with_terrain_copies(Config cfg, const std::string& dir) {
  for (std::size_t i = 0; i < cfg.batch.terrain_files.size(); ++i)
    cfg.batch.terrain_files[i] = copy_base(dir, static_cast<int>(i)) + ".csv";
  return cfg;
}

void copy_terrain_copies(const std::string& from, const std::string& to, int count) {
  make_dirs(to + "/terrains");
  for (int i = 0; i < count; ++i)
    for (const char* ext : {".csv", ".obstacles.csv"}) {
      const std::string src = copy_base(from, i) + ext;
      if (path_kind(src) == PathKind::regular) write_file_atomic(copy_base(to, i) + ext, read_file_nofollow(src));
    }
  write_file_atomic(to + "/terrains.csv", read_file_nofollow(from + "/terrains.csv"));
}

void restamp_manifest(const BatchCheck& c, const Config& cfg, const std::vector<std::string>& rewritten) {
  if (!c.has_manifest || !c.complete || !c.manifest.value("files", nlohmann::json()).is_object()) return;
  const std::string path = c.dir + "/manifest.json";
  nlohmann::ordered_json m = nlohmann::ordered_json::parse(read_file_nofollow(path));
  m["hash_scheme"] = kHashScheme;
  m["config_hash"] = config_hash(cfg);
  m["terrain_set_hash"] = c.terrain_set_hash;
  for (const char* name : kRunFiles) m["files"][name] = fnv1a_hex(read_file_nofollow(c.dir + "/" + name));
  // a script that checks what it reads must not be told the layout a rewritten file had before
  for (const std::string& name : rewritten) m["csv_schema"][name] = csv_schema_version(name);
  write_file_atomic(path, m.dump(2) + "\n");
}

nlohmann::json makers_of(const std::vector<nlohmann::json>& manifests) {
  nlohmann::json out = nlohmann::json::array();
  for (const nlohmann::json& m : manifests) {
    nlohmann::json who = {{"version", m.value("version", std::string("?"))},
                          {"git_commit", m.value("git_commit", std::string("?"))}};
    bool seen = false;
    for (const nlohmann::json& o : out) seen = seen || o == who;
    if (!seen) out.push_back(who);
  }
  return out;
}

}  // namespace hop
