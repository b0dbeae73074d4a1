#pragma once
// What a run writes and when (the deck's Output section; setup/output_input.hpp reads it).
#include <string>
#include <vector>

namespace pdimpact {

struct OutputSettings {
  std::string directory;
  int snapshots = 10;            // evenly spaced over the run
  double snapshot_interval = 0;  // [s] instead of `snapshots` where > 0
  std::vector<std::string> fields;
  int history_interval = 10;
  double progress_interval = 5.0;  // wall seconds
  bool stop_when_decided = true;   // end a shot at perforation or rebound
  int checkpoint_interval = 0;     // steps between checkpoints; 0: none
};

}  // namespace pdimpact
