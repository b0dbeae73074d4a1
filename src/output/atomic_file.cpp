#include "pdimpact/output/atomic_file.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "pdimpact/core/error.hpp"
#include "pdimpact/parallel/comm.hpp"

namespace pdimpact::output {

void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write) {
  const std::string temporary = path + ".partial";
  try {
    write(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw RunError("cannot write " + path + ": " + ec.message());
  }
}

void write_atomically_together(const std::string& path, double data_bytes,
                               const std::function<void(const std::string&)>& write) {
  // The free space as rank 0 sees it, on every rank (-1: unknown, then no check).
  double free_bytes = -1;
  if (comm::root()) {
    std::error_code ec;
    const auto space = std::filesystem::space(std::filesystem::path(path).parent_path(), ec);
    if (!ec) free_bytes = static_cast<double>(space.available);
  }
  free_bytes = comm::max(free_bytes);
  // HDF5's own structures: a few kB per dataset; the margin covers them with room to spare.
  const double needed = 1.05 * data_bytes + 256.0 * 1024;
  if (free_bytes >= 0 && free_bytes < needed) {
    std::ostringstream os;
    os << std::setprecision(3) << "cannot write " << path << ": it needs about " << needed / 1048576
       << " MiB and " << free_bytes / 1048576 << " MiB are free (is the disk full?)";
    throw RunError(os.str());
  }
  if (comm::root()) {
    write_atomically(path, write);
    return;
  }
  write(path + ".partial");
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw RunError("cannot write " + temporary);
  });
}

void make_directory(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw RunError("cannot create output directory " + path + ": " + ec.message());
}

bool is_output_file_name(const std::string& name) {
  for (const char* ours : {"mesh.h5", "fields.xdmf", "impactor.xdmf", "history.csv", "summary.txt",
                           "checkpoint.h5", "shot.csv", "deck_as_run.xml"}) {
    if (name == ours) return true;
  }
  // snapshot_<8 digits>.h5
  const std::string prefix = "snapshot_", suffix = ".h5";
  if (name.size() != prefix.size() + 8 + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return false;
  }
  return std::all_of(name.begin() + prefix.size(), name.end() - suffix.size(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

void remove_previous_output(const std::string& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) return;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    std::string name = entry.path().filename().string();
    const std::string partial = ".partial";  // a file being written (atomic_file.hpp)
    if (name.size() > partial.size() &&
        name.compare(name.size() - partial.size(), partial.size(), partial) == 0) {
      name.resize(name.size() - partial.size());
    }
    if (is_output_file_name(name) && entry.is_regular_file()) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
}

}  // namespace pdimpact::output
