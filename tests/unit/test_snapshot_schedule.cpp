// When a run writes its snapshots (driver/run_observers.hpp, SnapshotSchedule): an even
// schedule over the run's steps, one by a Snapshot Interval, a restart that keeps the schedule
// of the run it continues, and a shot that ends early.
#include <gtest/gtest.h>

#include <vector>

#include "pdimpact/driver/run_observers.hpp"

namespace pdimpact {
namespace {

std::vector<long> due_steps(SnapshotSchedule s, long first, long total) {
  std::vector<long> steps;
  for (long step = first; step <= total; ++step) {
    if (s.due(step, total)) steps.push_back(step);
  }
  return steps;
}

TEST(SnapshotSchedule, EvenScheduleEndsAtTheLastStep) {
  EXPECT_EQ(due_steps(SnapshotSchedule(4, 0, 1e-6), 1, 100), (std::vector<long>{25, 50, 75, 100}));
  // More snapshots than steps: one per step.
  EXPECT_EQ(due_steps(SnapshotSchedule(10, 0, 1e-6), 1, 3), (std::vector<long>{1, 2, 3}));
  EXPECT_FALSE(SnapshotSchedule(0, 0, 1e-6).on());
}

TEST(SnapshotSchedule, IntervalIsRoundedToSteps) {
  // 2.5 us at 1 us steps: due at round(2.5 k) = 3 (2.5 rounds away from zero), 5, 8, 10.
  EXPECT_EQ(due_steps(SnapshotSchedule(0, 2.5e-6, 1e-6), 1, 10), (std::vector<long>{3, 5, 8, 10}));
}

TEST(SnapshotSchedule, RestartKeepsTheScheduleOfTheRunItContinues) {
  SnapshotSchedule s(4, 0, 1e-6);
  s.skip_to(60, 100);  // the first run wrote 25 and 50
  EXPECT_EQ(due_steps(s, 61, 100), (std::vector<long>{75, 100}));
}

TEST(SnapshotSchedule, ShotDecidedEarlyGetsOneAtItsLastStep) {
  SnapshotSchedule s(4, 0, 1e-6);
  EXPECT_FALSE(s.due(24, 100));
  EXPECT_TRUE(s.due(25, 100));
  // Decided at step 37: the run's steps are now 37, and the snapshots due by then (at 18 and
  // 28 of 37) are one, taken at once.
  EXPECT_TRUE(s.due(37, 37));
  EXPECT_FALSE(s.due(37, 37));
}

}  // namespace
}  // namespace pdimpact
