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
  Progress(std::ostream& out, long total_steps, double interval_seconds, bool may_end_early = false)
      : out_(out), total_(total_steps), interval_(interval_seconds), bound_(may_end_early) {}
  /// Prints when the interval has passed since the last line, or `force`; `state`, called only
  /// then, is appended.
  void update(long step, double time, bool force = false,
              const std::function<std::string()>& state = {});
  double elapsed() const { return timer_.seconds(); }
  /// A run that ends early (a decided shot) ends at `total_steps`.
  void set_total(long total_steps) { total_ = total_steps; }

 private:
  std::ostream& out_;
  long total_;
  double interval_;
  double last_ = 0;
  bool bound_;
  Kokkos::Timer timer_;
};

}  // namespace pdimpact
