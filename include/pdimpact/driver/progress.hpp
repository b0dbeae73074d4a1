#pragma once
// Progress lines for long runs: step, simulated time, percent, wall time and ETA, at most once
// per interval of wall time.
#include <Kokkos_Core.hpp>
#include <iosfwd>

namespace pdimpact {

class Progress {
 public:
  Progress(std::ostream& out, long total_steps, double interval_seconds)
      : out_(out), total_(total_steps), interval_(interval_seconds) {}
  /// Prints when the interval has passed since the last line, or `force`.
  void update(long step, double time, bool force = false);
  double elapsed() const { return timer_.seconds(); }
  /// A run that ends early (a decided shot) ends at `total_steps`.
  void set_total(long total_steps) { total_ = total_steps; }

 private:
  std::ostream& out_;
  long total_;
  double interval_;
  double last_ = 0;
  Kokkos::Timer timer_;
};

}  // namespace pdimpact
