#pragma once
// What a run writes as it goes, as observers of the time loop (Simulation::run): field
// snapshots on a schedule, history rows, checkpoints. Each is told about every step once it is
// taken; the loop keeps the run's control (shot decisions, extensions, progress lines).
#include <optional>
#include <string>

#include "pdimpact/core/types.hpp"
#include "pdimpact/output/field_writer.hpp"
#include "pdimpact/output/history_writer.hpp"

namespace pdimpact {

class Simulation;

struct StepEvent {
  long step = 0;
  long total_steps = 0;   // the run's last step as it now stands (a decided shot ends early)
  bool last = false;      // step == total_steps
  bool extended = false;  // an undecided shot ran on past End Time
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Before the first step, with the initial state (or a restart's).
  virtual void start() {}
  virtual void after_step(const StepEvent& e) = 0;
  virtual void finish() {}
};

/// When snapshots are due. Snapshot k of S is due at step round(k N / S) (N the run's steps as
/// they stand): evenly spaced, the last at the final step; with more snapshots than steps, one
/// per step. With a Snapshot Interval h instead, snapshot k is due at step round(k h / dt),
/// however long the run goes.
class SnapshotSchedule {
 public:
  SnapshotSchedule(int count, double interval, double dt);
  bool on() const { return interval_ > 0 || count_ > 0; }
  bool by_interval() const { return interval_ > 0; }
  /// Counts as taken the snapshots due up to `step` (a restarted run keeps the schedule of the
  /// run it continues).
  void skip_to(long step, long total_steps);
  /// Whether a snapshot is due at `step`; counts it (and any it passed) as taken.
  bool due(long step, long total_steps);

 private:
  long due_step(long k, long total_steps) const;
  long count_;  // the number of snapshots; unbounded with an interval
  double interval_, dt_;
  long taken_ = 0;
};

/// Snapshots of the deck's Output Fields (damage brings each bond model's damage by family)
/// into fields.xdmf, with the impactor's surface into impactor.xdmf. Every rank writes its
/// block (collective).
class SnapshotObserver final : public RunObserver {
 public:
  SnapshotObserver(Simulation& sim, const std::string& directory);
  void start() override;
  void after_step(const StepEvent& e) override;

 private:
  void snapshot();
  Simulation& sim_;
  SnapshotSchedule schedule_;
  output::FieldWriter fields_;  // writes mesh.h5 at once, snapshots or none
  ScalarField damage_;
  long snapshot_step_ = -1;
};

/// A history row (Simulation::history_row, collective) every History Interval steps and at the
/// last; rank 0 writes history.csv. Where no boundary condition does work
/// (Simulation::closed_system), a total energy that has grown by more than kEnergyGrowth of its
/// first row's ends the run with a RunError: explicit integration gone unstable creates energy,
/// and its results are not a shot's.
class HistoryObserver final : public RunObserver {
 public:
  static constexpr double kEnergyGrowth = 0.05;
  HistoryObserver(Simulation& sim, const std::string& directory, int interval);
  void start() override { record(); }
  void after_step(const StepEvent& e) override;
  void finish() override;

 private:
  void record();
  Simulation& sim_;
  int interval_;
  std::optional<output::HistoryWriter> history_;
  double first_total_ = 0;
  bool recorded_ = false;
};

/// checkpoint.h5 every `interval` steps but at the last (collective).
class CheckpointObserver final : public RunObserver {
 public:
  CheckpointObserver(Simulation& sim, const std::string& directory, int interval)
      : sim_(sim), path_(directory + "/checkpoint.h5"), interval_(interval) {}
  void after_step(const StepEvent& e) override;

 private:
  Simulation& sim_;
  std::string path_;
  int interval_;
};

}  // namespace pdimpact
