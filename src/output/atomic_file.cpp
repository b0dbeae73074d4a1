#include "pdimpact/output/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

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

void write_atomically_together(const std::string& path,
                               const std::function<void(const std::string&)>& write) {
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

void remove_previous_output(const std::string& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) return;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = name.rfind("snapshot_", 0) == 0 || name == "mesh.h5" ||
                      name == "fields.xdmf" || name == "history.csv" || name == "summary.txt" ||
                      name == "checkpoint.h5" ||
                      (name.size() > 8 && name.compare(name.size() - 8, 8, ".partial") == 0);
    if (ours && entry.is_regular_file()) std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace pdimpact::output
