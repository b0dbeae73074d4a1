#include "pdimpact/output/history_writer.hpp"

#include <algorithm>
#include <filesystem>

#include "pdimpact/core/error.hpp"

namespace pdimpact::output {

HistoryWriter::HistoryWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns.size()), out_(path + ".partial", std::ios::trunc) {
  if (!out_) throw RunError("cannot write " + path + ".partial");
  out_.precision(17);  // round trip: comparisons see the values, not their printing
  for (std::size_t c = 0; c < columns.size(); ++c) header_ += (c ? "," : "") + columns[c];
  out_ << header_ << '\n';
}

void HistoryWriter::carry_over(const std::string& earlier, long first_step) {
  std::ifstream in(earlier);
  if (!in) in.open(earlier + ".partial");
  std::string line;
  if (!in || !std::getline(in, line) || line != header_) return;
  while (std::getline(in, line)) {
    // A killed run's last row may be cut short: only whole rows, in step order.
    if (static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1 != columns_) break;
    if (std::stod(line) >= static_cast<double>(first_step)) break;
    out_ << line << '\n';
  }
  out_.flush();
  if (!out_) throw RunError("cannot write " + path_ + ".partial");
}

void HistoryWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) throw RunError("history row with the wrong number of columns");
  for (std::size_t c = 0; c < values.size(); ++c) out_ << (c ? "," : "") << values[c];
  out_ << '\n';
  out_.flush();
  if (!out_) throw RunError("cannot write " + path_ + ".partial");
}

void HistoryWriter::finish() {
  out_.close();
  if (!out_) throw RunError("cannot write " + path_ + ".partial");
  std::error_code ec;
  std::filesystem::rename(path_ + ".partial", path_, ec);
  if (ec) throw RunError("cannot rename " + path_ + ".partial: " + ec.message());
}

}  // namespace pdimpact::output
