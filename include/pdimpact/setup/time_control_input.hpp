#pragma once
// Reads the Solver section's time stepping against the model's stable step.
#include "pdimpact/input/section.hpp"
#include "pdimpact/solver/time_control.hpp"

namespace pdimpact {

/// The step and the run's length from `solver`: the step is Safety Factor x `stable_dt` [s]
/// unless Time Step is given (then at most that, unless Force Time Step); exactly one of End
/// Time and Number of Steps, giving between 1 and 1e10 steps. A shot (`shot`) that is stopped
/// when decided (`stop_when_decided`) and runs to an End Time may be extended by its Maximum
/// Extension (default 3 x End Time), in chunks of half the steps to End Time; its stable step
/// includes the impactor's contact stiffness (a too-long Time Step's message says so). Throws
/// InputError naming the parameter.
TimeControl read_time_control(const input::Section& solver, double stable_dt, bool shot,
                              bool stop_when_decided);

}  // namespace pdimpact
