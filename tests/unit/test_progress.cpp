// Progress lines (driver/progress.hpp): the ETA comes from the rate of the steps this process
// ran, so a run restarted near its end does not report the time of the steps before it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <thread>

#include "pdimpact/driver/progress.hpp"

namespace pdimpact {
namespace {

/// The wall time and ETA of a progress line [s].
void wall_and_eta(const std::string& line, double& wall, double& eta) {
  const auto at = line.find("wall ");
  ASSERT_NE(at, std::string::npos) << line;
  ASSERT_EQ(std::sscanf(line.c_str() + at, "wall %lf s  ETA %lf s", &wall, &eta), 2) << line;
}

TEST(Progress, RestartedRunsEtaComesFromTheStepsItRan) {
  std::ostringstream out;
  Progress progress(out, 900, 1000, 0.0);  // restarted at step 900 of 1000
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  progress.update(950, 1e-3, true);  // half of its 100 steps in ~0.4 s: as long again to go
  double wall = 0, eta = 0;
  wall_and_eta(out.str(), wall, eta);
  EXPECT_GE(wall, 0.4);
  // Printed to 0.1 s; counting the 900 steps before the restart would give wall / 19.
  EXPECT_NEAR(eta, wall, 0.11);
}

TEST(Progress, FreshRunsEtaScalesWithTheStepsLeft) {
  std::ostringstream out;
  Progress progress(out, 0, 400, 0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  progress.update(100, 1e-3, true);  // a quarter in ~0.3 s: three times that to go
  double wall = 0, eta = 0;
  wall_and_eta(out.str(), wall, eta);
  // Both printed to 0.1 s: |eta - 3 wall| <= 0.05 + 3 x 0.05.
  EXPECT_NEAR(eta, 3 * wall, 0.2 + 1e-9);
}

}  // namespace
}  // namespace pdimpact
