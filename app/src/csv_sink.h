#pragma once
// CSV output: a header row, then one row per sample. Columns are `<entity>.<quantity>_<unit>`
// after the scenario's entity ids (docs/outputs.md). Numbers are printed with %.17g, an exact
// record of the doubles, so identical runs give byte-identical files.

#include <cstdio>
#include <string>
#include <vector>

#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/outputs.h"

namespace liftsim::app {

std::vector<std::string> CsvColumns(const Model& model);

// Appends one row (with the trailing newline) for `outputs` to *line.
void FormatCsvRow(const Model& model, const Outputs& outputs, std::string* line);

class CsvWriter {
 public:
  // Opens `path` for writing; ok() tells whether it worked, error() why not.
  CsvWriter(const Model& model, const std::string& path);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  bool ok() const { return file_ != nullptr && !failed_; }
  const std::string& error() const { return error_; }
  void Write(const Outputs& outputs);
  // Flushes and closes; returns false (with error()) when anything failed to be written.
  bool Close();
  std::uint64_t rows() const { return rows_; }

 private:
  const Model& model_;
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string line_;
  std::string error_;
  bool failed_ = false;
  std::uint64_t rows_ = 0;
};

}  // namespace liftsim::app
