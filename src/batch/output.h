// output.h: a batch directory on disk — the output-directory rules and the run journal.
//
// Durability: every finished run is appended to DIR/journal.log as one self-checking record (a
// header line with the run index, line counts, byte length and a hash, then its runs/strides/events
// lines) in a single write(). A SIGKILL therefore loses only runs in flight; a torn tail record is
// detected and dropped on --resume. When every run of the batch (or shard) is done, the sorted CSVs
// are assembled from the journal into temporary files and renamed into place, the manifest is
// written, and the journal is removed.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "util/errors.h"
#include "util/files.h"
#include "util/hash.h"

namespace hop {

enum class OutDirMode { fresh, resume, force };

/// Checks the output directory before anything is written: a non-empty directory is refused
/// (UsageError) unless resume or force. With force, removes hopbench's own files in it (nothing else).
/// Returns true when the directory already holds a batch (resume).
bool prepare_output_dir(const std::string& dir, OutDirMode mode);

/// One finished run as it goes into the journal.
struct JournalEntry {
  std::string runs_line;                   ///< one runs.csv line
  std::vector<std::string> stride_lines;   ///< strides.csv lines of this run
  std::vector<std::string> event_lines;    ///< events.csv lines of this run
};

/// The append-only journal of finished runs (DIR/journal.log).
class Journal {
 public:
  /// Opens (creating) the journal; reads the records already there, dropping a torn tail.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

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
  std::string path_;
  int fd_ = -1;
  std::map<std::int64_t, Where> index_;
  std::int64_t end_ = 0;
};

}  // namespace hop
