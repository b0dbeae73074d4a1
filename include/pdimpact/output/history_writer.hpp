#pragma once
// Time histories as CSV. Rows stream into history.csv.partial during the run; finish() renames it
// to history.csv, so a run that stops early leaves a file whose name says it is partial.
#include <fstream>
#include <string>
#include <vector>

namespace pdimpact::output {

class HistoryWriter {
 public:
  HistoryWriter(const std::string& path, const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);
  void finish();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t columns_;
  std::ofstream out_;
};

}  // namespace pdimpact::output
