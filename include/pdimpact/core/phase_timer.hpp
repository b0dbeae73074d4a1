#pragma once
// Wall time per phase of the time step (bond forces, integration, boundary conditions, output).
#include <Kokkos_Core.hpp>
#include <map>
#include <string>

namespace pdimpact {

class PhaseTimer {
 public:
  /// Times `work()` under `phase`, fencing so asynchronous backends are measured too.
  template <class Work>
  void time(const std::string& phase, Work&& work) {
    Kokkos::Timer timer;
    work();
    Kokkos::fence();
    seconds_[phase] += timer.seconds();
  }
  const std::map<std::string, double>& seconds() const { return seconds_; }
  void reset() { seconds_.clear(); }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace pdimpact
