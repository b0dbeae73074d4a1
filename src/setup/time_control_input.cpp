#include "pdimpact/setup/time_control_input.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace pdimpact {

TimeControl read_time_control(const input::Section& solver, double stable_dt, bool shot,
                              bool stop_when_decided) {
  TimeControl t;
  t.safety_factor = solver.real("Safety Factor");
  const double limit = t.safety_factor * stable_dt;
  t.dt = limit;
  if (solver.has("Time Step")) {
    t.dt = solver.quantity("Time Step", units::kTime);
    if (t.dt > limit && !solver.boolean("Force Time Step")) {
      std::ostringstream os;
      os << units::format(t.dt, units::kTime)
         << " exceeds Safety Factor x stable step = " << t.safety_factor << " x "
         << units::format(stable_dt, units::kTime) << " = " << units::format(limit, units::kTime)
         << (shot ? " (the stable step includes the impactor's contact stiffness)" : "")
         << "; reduce it, remove it to use the limit, or set Force Time Step to true";
      solver.fail("Time Step", os.str());
    }
  }
  const long steps = solver.integer("Number of Steps");
  t.has_end_time = solver.has("End Time");
  if ((steps > 0) == t.has_end_time) {
    solver.fail(t.has_end_time ? "Number of Steps" : "End Time",
                "give exactly one of End Time and Number of Steps");
  }
  // A run of no step, or of more than anyone could wait for, is a unit slip or a degenerate
  // material, not a simulation.
  constexpr double kMostSteps = 1e10;
  const double ratio = t.has_end_time ? solver.quantity("End Time", units::kTime) / t.dt : steps;
  if (!(ratio >= 1 - 1e-9) || !(ratio <= kMostSteps)) {
    std::ostringstream os;
    os << std::setprecision(3) << "gives " << ratio << " steps of "
       << units::format(t.dt, units::kTime) << "; a run needs at least one and at most "
       << kMostSteps << " (check the units, the time step and the materials)";
    solver.fail(t.has_end_time ? "End Time" : "Number of Steps", os.str());
  }
  t.total_steps = t.has_end_time ? static_cast<long>(std::ceil(ratio - 1e-9)) : steps;
  t.max_steps = t.total_steps;
  if (shot) {
    t.extension_chunk = std::max(1L, t.total_steps / 2);
    // A run of a fixed length (Number of Steps, or Stop When Decided false) is not extended.
    const double extension = !t.has_end_time || !stop_when_decided ? 0.0
                             : solver.has("Maximum Extension")
                                 ? solver.quantity("Maximum Extension", units::kTime)
                                 : 3 * t.total_steps * t.dt;
    t.max_steps = t.total_steps + static_cast<long>(std::ceil(extension / t.dt - 1e-9));
  }
  return t;
}

}  // namespace pdimpact
