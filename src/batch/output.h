// output.h: a batch directory on disk — the output-directory rules, its lock and the run journal.
//
// Durability: every finished run is appended to DIR/journal.log as one self-checking record (a
// header line with the run index, line counts, byte length and a hash over that header and the
// lines, then its runs/strides/events lines) in a single write(). A SIGKILL therefore loses only
// runs in flight; a torn or damaged record is detected and dropped (its run is run again) on
// --resume. The journal is the first file a batch writes: its first line names the journal format,
// the kind of batch, the config hash and the shard, so a folder is demonstrably a hopbench batch,
// and a resume is checked against the config it started with even without manifest.json. When
// every run of the batch (or shard) is done, the sorted CSVs are assembled from the journal into
// temporary files and renamed into place, the manifest is written, and the journal is removed.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/errors.h"
#include "util/files.h"
#include "util/hash.h"

namespace hop {

// --- the journal -------------------------------------------------------------------------------

/// The journal format this hopbench writes and resumes (its first line: "hopbench-journal 3 ...").
constexpr int kJournalVersion = 3;

/// The first records of a journal: what batch the folder holds.
struct JournalHead {
  int version = 0;               ///< 0: no journal (or not one); 1, 2: an older hopbench's; 3: this one
  std::string kind;              ///< "run" (hopbench run) or "merge" (an unfinished hopbench merge)
  std::string config_hash;       ///< of the resolved config, as manifest.json's config_hash
  std::string shard;             ///< "K/N"
  std::string terrain_set_hash;  ///< empty until the terrain files are written
};

/// Reads the head of DIR/journal.log without writing anything and without following a link.
/// version 0 when there is no such file or its first line is not a journal's.
JournalHead read_journal_head(const std::string& path);

/// One finished run as it goes into the journal.
struct JournalEntry {
  std::string runs_line;                   ///< one runs.csv line
  std::vector<std::string> stride_lines;   ///< strides.csv lines of this run
  std::vector<std::string> event_lines;    ///< events.csv lines of this run
};

/// The append-only journal of finished runs (DIR/journal.log).
class Journal {
 public:
  /// Writes a new journal holding only its head (a temporary file renamed into place, so the
  /// journal is there whole or not at all). Throws RuntimeFailure.
  static void create(const std::string& path, const std::string& kind, const std::string& config_hash,
                     const std::string& shard);
  /// Opens an existing journal of this format (never through a link) and reads its records,
  /// dropping a torn or damaged record and everything after it. Throws RuntimeFailure.
  /// `read_only` (a report of a batch another process may be writing): opened for reading, and a
  /// torn or damaged tail — perhaps a record being written right now — is ignored, never cut off;
  /// such a journal cannot be appended to.
  explicit Journal(const std::string& path, bool read_only = false);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  const JournalHead& head() const { return head_; }
  /// Records the terrain-set hash once the terrain files are written.
  void set_terrain_set_hash(const std::string& hash);
  /// Appends one finished run (thread-safe; one write() call).
  void append(std::int64_t run_index, const JournalEntry& e);
  /// Run indices with a complete record.
  std::vector<std::int64_t> done() const;
  bool has(std::int64_t run_index) const;
  /// Reads the record of one run back.
  JournalEntry read(std::int64_t run_index) const;
  const std::string& path() const { return path_; }

 private:
  struct Where {
    std::int64_t offset;
    std::int64_t length;
    int strides, events;
  };
  void append_raw(const std::string& record);
  std::string path_;
  int fd_ = -1;
  JournalHead head_;
  std::map<std::int64_t, Where> index_;
  std::int64_t end_ = 0;
};

// --- the output directory ----------------------------------------------------------------------

enum class OutDirMode {
  fresh,   ///< a new, empty or absent folder (merge: also its own unfinished output)
  resume,  ///< finish the batch there (or start one in an empty folder)
  force,   ///< replace the batch there: its own files are removed, nothing else
};

/// What an output folder holds, found without writing anything.
struct FolderContents {
  enum class State {
    absent,   ///< no such folder
    empty,    ///< empty, or only the scratch files of a run killed in its first moment
    batch,    ///< a hopbench batch: a journal or a manifest.json of a batch
    foreign,  ///< anything else: a folder hopbench did not write
  };
  State state = State::absent;
  JournalHead journal;            ///< version 0 when there is no journal
  bool has_manifest = false;      ///< manifest.json of a batch (valid JSON with a batch's keys)
  nlohmann::json manifest;
  std::string foreign_entry;      ///< for foreign: the first entry that is not hopbench's
};

/// An output folder checked and held for the whole command. The checks come first and write nothing:
/// `--out ""`, a path that is not a directory, a non-empty folder in fresh mode, a folder that is
/// not a batch for --resume and --force, a symbolic link or a non-regular file under a batch's own
/// names, a folder another hopbench holds — all UsageError (exit 2). Then the folder is created if
/// need be and locked (DirLock) until the object is destroyed; with force (and for merge, over its
/// own unfinished output) the batch's own files are removed, nothing else. A command that is refused
/// after the lock (e.g. a resume whose config differs) leaves the folder as it found it.
class OutputDir {
 public:
  /// `command` is "run", "merge" or "terrain" (the advice in the messages, and what merge may redo).
  OutputDir(const std::string& dir, OutDirMode mode, const std::string& command);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// What the folder held when the lock was taken (after a force: empty).
  const FolderContents& found() const { return found_; }
  /// The command starts writing: from now on the folder is its output (kept whatever happens, the
  /// lock file removed at the end).
  void writing();
  /// The command failed after writing (exit 3, e.g. a merge that cannot finish): remove the
  /// batch's own files again, and the folder if this command created it.
  void discard();
  const std::string& path() const { return dir_; }

 private:
  std::string dir_;
  std::vector<std::string> created_dirs_;  ///< the folders this command created, deepest first
  bool writing_ = false, discarded_ = false;
  FolderContents found_;
  std::unique_ptr<DirLock> lock_;
};

/// Inspects `dir` (see FolderContents). Throws UsageError for a symbolic link or a non-regular file
/// under one of a batch's own names, inside a batch.
FolderContents inspect_output_dir(const std::string& dir);
/// Throws UsageError (exit 2) naming `what` and dir unless a file can be created in dir (a probe
/// file, removed at once): a read-only folder or file system is bad input, found before anything
/// is written (root ignores permission bits, so access() would not do).
void require_writable_dir(const std::string& dir, const std::string& what);

/// output_file_target (util/files.h), and refuses (UsageError) a file that a batch in its folder
/// writes: runs.csv, report.html, terrains/T0000.csv, ... of a folder with manifest.json or
/// journal.log. For the files a command writes beside a batch (report --out, compare --out, replay
/// --trace and --svg).
std::string output_file_beside_batches(const std::string& option, const std::string& path);

/// Removes the files a batch writes in `dir` (exact names, also their temporary files and the
/// terrain files T####.csv, .obstacles.csv, .svg) and terrains/ if it is then empty; nothing else.
void remove_batch_files(const std::string& dir);

}  // namespace hop
