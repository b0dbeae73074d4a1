#pragma once
// `pdimpact v50`: a series of shots that brackets the ballistic limit. Each shot is a fresh run
// of the deck with the impactor's speed replaced (its direction kept). By bisection between a
// non-perforating Lower Velocity and a perforating Upper Velocity until the bracket is below the
// Tolerance, or at the listed Velocities. V50 is the middle of the final bracket (highest
// non-perforating and lowest perforating speed); a Lambert-Jonas curve
// v_r = a (v^p - v_bl^p)^(1/p), with p = 2, is fitted to the perforating shots.
#include <iosfwd>
#include <string>
#include <vector>

#include "pdimpact/contact/shot_outcome.hpp"
#include "pdimpact/input/deck.hpp"
#include "pdimpact/input/schema.hpp"

namespace pdimpact {

struct Shot {
  double impact_velocity = 0;    // [m/s]
  double residual_velocity = 0;  // along the axis; < 0 rebound [m/s]
  Outcome outcome = Outcome::Undecided;
  double absorbed_energy = 0;  // [J]
  double peak_force = 0;       // [N]
  double wall_seconds = 0;
  std::string directory;
};

struct BallisticLimit {
  std::vector<Shot> shots;
  double highest_stopped = 0;    // fastest shot that did not perforate [m/s]
  double lowest_perforated = 0;  // slowest perforating shot [m/s]
  double v50 = 0;                // middle of the bracket [m/s]
  bool bracketed = false;
  double fit_a = 0, fit_p = 2, fit_vbl = 0;  // Lambert-Jonas
  bool fitted = false;
};

input::SchemaPtr ballistic_limit_schema();

/// Runs the series, writing each shot under `directory`/shot_NN, shots.csv and v50.txt. With
/// `resume`, shots already in `directory`/shots.csv (an interrupted series of the same deck)
/// are taken from it when the series reaches them at the same speed, not run again.
BallisticLimit run_ballistic_limit(const input::Deck& deck, const std::string& directory,
                                   std::ostream& log, bool resume = false);

/// Least-squares Lambert-Jonas fit (p = 2) of the perforating shots, with v_bl searched in
/// [highest_stopped, lowest_perforated].
void fit_lambert_jonas(BallisticLimit& result);

}  // namespace pdimpact
