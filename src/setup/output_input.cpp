#include "pdimpact/setup/output_input.hpp"

#include <algorithm>
#include <sstream>

namespace pdimpact {
namespace {

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string default_directory(const std::string& deck_file) {
  std::string stem = deck_file.substr(deck_file.find_last_of('/') + 1);
  if (auto dot = stem.rfind('.'); dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
  return stem + "_output";
}

}  // namespace

OutputSettings read_output_settings(const input::Section& output, const input::Section& solver,
                                    const std::string& deck_file) {
  OutputSettings s;
  s.directory = output.text("Directory");
  if (s.directory.empty()) s.directory = default_directory(deck_file);
  if (output.has("Snapshots") && output.has("Snapshot Interval")) {
    output.fail("Snapshot Interval", "give Snapshots or Snapshot Interval, not both");
  }
  s.snapshots = output.has("Snapshots") ? output.integer("Snapshots") : 10;
  if (output.has("Snapshot Interval")) {
    s.snapshot_interval = output.quantity("Snapshot Interval", units::kTime);
    s.snapshots = 0;
  }
  s.fields = split_words(output.text("Fields"));
  for (std::size_t k = 0; k < s.fields.size(); ++k) {
    const std::string& f = s.fields[k];
    if (f != "displacement" && f != "velocity" && f != "force" && f != "damage") {
      output.fail("Fields",
                  "unknown field '" + f + "'; valid: displacement, velocity, force, damage");
    }
    if (std::find(s.fields.begin(), s.fields.begin() + k, f) != s.fields.begin() + k) {
      output.fail("Fields", "'" + f + "' is listed twice");
    }
  }
  s.history_interval = output.integer("History Interval");
  s.progress_interval = output.quantity("Progress Interval", units::kTime);
  s.stop_when_decided = solver.boolean("Stop When Decided");
  s.checkpoint_interval = output.integer("Checkpoint Interval");
  return s;
}

}  // namespace pdimpact
