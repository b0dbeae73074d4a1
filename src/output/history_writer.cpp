#include "pdimpact/output/history_writer.hpp"

#include <filesystem>

#include "pdimpact/core/error.hpp"

namespace pdimpact::output {

HistoryWriter::HistoryWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns.size()), out_(path + ".partial", std::ios::trunc) {
  if (!out_) throw RunError("cannot write " + path + ".partial");
  out_.precision(17);  // round trip: comparisons see the values, not their printing
  for (std::size_t c = 0; c < columns.size(); ++c) out_ << (c ? "," : "") << columns[c];
  out_ << '\n';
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
