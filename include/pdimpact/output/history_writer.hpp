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
  /// A continued run's record of the steps before `first_step`: the rows of the run it continues
  /// (`earlier`: its history.csv, or history.csv.partial where that run was killed) with a step
  /// below `first_step`, where that file has this writer's columns.
  void carry_over(const std::string& earlier, long first_step);
  void finish();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t columns_;
  std::string header_;
  std::ofstream out_;
};

}  // namespace pdimpact::output
