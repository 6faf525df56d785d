// schema.h: the layout version of every file hopbench writes, for scripts that check
// what they read: manifest.json `csv_schema` maps each batch file to its version, and
// docs/schema.md is schema_markdown() (checked by tests/eval/output_files_test.cpp).
//
// A file's version goes up whenever its columns change (one added, renamed or given another
// meaning); the readers of the tool accept the versions in `read_versions` and refuse the others.
#pragma once

#include <string>
#include <vector>

namespace hop {

/// One file family.
struct CsvSchema {
  std::string file;                        ///< name in the batch directory ("runs.csv", "terrains/T*.csv")
  int version = 1;                         ///< the layout hopbench writes now
  std::string columns;                     ///< its header, comma-separated, without '\n'
  bool in_batch_dir = true;                ///< false: written elsewhere (compare --out, --out-boundaries)
  std::string read_versions;               ///< the versions the tool's own readers accept ("" = not read back)
  std::vector<std::string> history;        ///< "N: what changed", oldest first
};

/// Every family, in the order of the README's table of output files.
const std::vector<CsvSchema>& csv_schemas();
/// The version hopbench writes for `file` (a CsvSchema::file); 0 when there is no such family.
int csv_schema_version(const std::string& file);
/// The table of docs/schema.md (Markdown), generated from csv_schemas().
std::string schema_markdown();

}  // namespace hop
