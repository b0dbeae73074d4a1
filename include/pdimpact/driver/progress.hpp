#pragma once
// Progress lines for long runs: step, simulated time, percent, wall time and ETA, at most once
// per interval of wall time. A run that may end early (a shot stops once decided) gives its ETA
// as a bound ("ETA <= ..."), and can add its state (the impactor's speed) to each line.
#include <Kokkos_Core.hpp>
#include <functional>
#include <iosfwd>
#include <string>

namespace pdimpact {

class Progress {
 public:
  /// `first_step`: where this process starts (a restart's step), so that the ETA comes from
  /// the rate of the steps it ran.
  Progress(std::ostream& out, long first_step, long total_steps, double interval_seconds,
           bool may_end_early = false)
      : out_(out),
        first_(first_step),
        total_(total_steps),
        interval_(interval_seconds),
        bound_(may_end_early) {}
  /// Prints when the interval has passed since the last line, or `force`; `state`, called only
  /// then, is appended.
  void update(long step, double time, bool force = false,
              const std::function<std::string()>& state = {});
  double elapsed() const { return timer_.seconds(); }
  /// A run that ends early (a decided shot) ends at `total_steps`.
  void set_total(long total_steps) { total_ = total_steps; }

 private:
  std::ostream& out_;
  long first_;
  long total_;
  double interval_;
  double last_ = 0;
  bool bound_;
  Kokkos::Timer timer_;
};

}  // namespace pdimpact
