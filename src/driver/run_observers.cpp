#include "pdimpact/driver/run_observers.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "pdimpact/contact/impactor_surface.hpp"
#include "pdimpact/core/error.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/gather.hpp"

namespace pdimpact {

SnapshotSchedule::SnapshotSchedule(int count, double interval, double dt)
    : count_(interval > 0 ? std::numeric_limits<long>::max() : count),
      interval_(interval),
      dt_(dt) {}

long SnapshotSchedule::due_step(long k, long total_steps) const {
  return by_interval() ? std::llround(static_cast<double>(k) * interval_ / dt_)
                       : std::llround(static_cast<double>(k) * total_steps / count_);
}

void SnapshotSchedule::skip_to(long step, long total_steps) {
  while (taken_ < count_ && due_step(taken_ + 1, total_steps) <= step) ++taken_;
}

bool SnapshotSchedule::due(long step, long total_steps) {
  if (!on() || taken_ >= count_ || step < due_step(taken_ + 1, total_steps)) return false;
  while (taken_ < count_ && step >= due_step(taken_ + 1, total_steps)) ++taken_;
  return true;
}

namespace {

std::optional<SurfaceMesh> impactor_body(const Simulation& sim) {
  if (!sim.impactor()) return std::nullopt;
  return impactor_surface(sim.impactor()->shape, sim.impactor()->axis);
}

}  // namespace

SnapshotObserver::SnapshotObserver(Simulation& sim, const std::string& directory)
    : sim_(sim),
      schedule_(sim.output().snapshots, sim.output().snapshot_interval, sim.time_step()),
      fields_(directory, sim.output_mesh(), impactor_body(sim)),
      damage_("pdimpact::damage", sim.nodes().owned) {
  if (!sim.continued_directory().empty()) fields_.carry_over(sim.continued_directory());
}

void SnapshotObserver::start() {
  schedule_.skip_to(sim_.step_count(), sim_.total_steps());
  if (schedule_.on()) snapshot();
}

void SnapshotObserver::after_step(const StepEvent& e) {
  if (schedule_.due(e.step, e.total_steps)) {
    snapshot();
  } else if (e.last && (e.extended || schedule_.by_interval()) && schedule_.on() &&
             snapshot_step_ != e.step) {
    snapshot();  // an even schedule was laid out for End Time: the extended end gets its own
  }
}

void SnapshotObserver::snapshot() {
  sim_.timers().time("output", [&] {
    const int global = sim_.global_node_count();
    auto block = [&](const auto& field) { return collect_nodes(field, sim_.partition(), global); };
    std::vector<output::FieldData> data;
    for (const auto& name : sim_.output().fields) {
      if (name == "displacement") data.push_back({name, 3, block(sim_.displacement()), "m"});
      if (name == "velocity") data.push_back({name, 3, block(sim_.velocity()), "m/s"});
      if (name == "force") data.push_back({name, 3, block(sim_.force()), "N/m^3"});
      if (name == "damage") {
        sim_.compute_damage(damage_);
        data.push_back({name, 1, block(damage_), "1"});
        for (const auto& model : sim_.bond_models()) {
          for (const auto& family : model->family_damage(sim_.nodes().owned)) {
            data.push_back({family.name, 1, block(family.values), "1"});
          }
        }
      }
    }
    if (const RigidImpactor* m = sim_.impactor()) {
      const output::RigidBodyState body{m->position, m->velocity};
      fields_.write(sim_.step_count(), sim_.time(), data, &body);
    } else {
      fields_.write(sim_.step_count(), sim_.time(), data);
    }
  });
  snapshot_step_ = sim_.step_count();
}

HistoryObserver::HistoryObserver(Simulation& sim, const std::string& directory, int interval)
    : sim_(sim), interval_(interval) {
  if (!comm::root()) return;
  history_.emplace(directory + "/history.csv", sim.history_columns());
  if (!sim.continued_directory().empty()) {
    history_->carry_over(sim.continued_directory() + "/history.csv", sim.step_count());
  }
}

void HistoryObserver::after_step(const StepEvent& e) {
  if (e.step % interval_ == 0 || e.last) record();
}

void HistoryObserver::record() {
  std::vector<double> row;
  sim_.timers().time("output", [&] {
    row = sim_.history_row();  // collective
    if (history_) history_->row(row);
  });
  const double total = row[kHistoryTotalEnergy];  // the same on every rank
  if (!recorded_) {
    first_total_ = total;
    recorded_ = true;
    return;
  }
  const double grown = total - first_total_;
  if (sim_.closed_system() && first_total_ > 0 && grown > kEnergyGrowth * first_total_) {
    std::ostringstream os;
    os << "the total energy grew from " << first_total_ << " J to " << total << " J by step "
       << sim_.step_count() << " (t = " << row[1]
       << " s) with no boundary condition doing work: the integration is unstable (a step too "
          "long for the state the run reached); lower Solver/Safety Factor"
       << (sim_.contact_substeps() > 1 ? " or give Solver/Contact Substeps 1" : "")
       << " (history.csv.partial holds the rows to here)";
    history_.reset();  // flushed, and left partial: the run did not end
    throw RunError(os.str());
  }
}

void HistoryObserver::finish() {
  if (history_) history_->finish();
}

void CheckpointObserver::after_step(const StepEvent& e) {
  if (interval_ > 0 && e.step % interval_ == 0 && !e.last) {
    sim_.timers().time("output", [&] { sim_.write_checkpoint(path_); });  // collective
  }
}

}  // namespace pdimpact
