#pragma once
// How long a run goes and in what steps: the step (the stable step times the safety factor, or
// the deck's own), the steps to End Time or the Number of Steps, and for a shot how far an
// undecided one may be extended past End Time.

namespace pdimpact {

struct TimeControl {
  double safety_factor = 0.8;
  double dt = 0;              // [s]
  long total_steps = 0;       // to End Time, or Number of Steps
  bool has_end_time = false;  // End Time given (else Number of Steps)
  // Shots only: steps added at a time to an undecided shot, and End Time plus the Maximum
  // Extension in steps (total_steps where a shot is not extended).
  long extension_chunk = 0;
  long max_steps = 0;
};

}  // namespace pdimpact
