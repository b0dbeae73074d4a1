// The time loop with its output: fields, histories, summary, progress.
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>

#include "pdimpact/driver/progress.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/output/field_writer.hpp"
#include "pdimpact/output/history_writer.hpp"
#include "pdimpact/solver/lamina_damage.hpp"

namespace pdimpact {
namespace {

std::vector<double> to_host(const VectorField& v) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), v);
  return std::vector<double>(h.data(), h.data() + h.span());
}
std::vector<double> to_host(const ScalarField& v) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), v);
  return std::vector<double>(h.data(), h.data() + h.span());
}

}  // namespace

RunSummary Simulation::run(std::ostream& log) {
  const std::string dir = output_.directory;
  output::remove_previous_output(dir);
  output::FieldWriter fields(dir, nodes_.x, nodes_.volume, nodes_.material, nodes_.region);
  output::HistoryWriter history(dir + "/history.csv", history_columns());
  const int n = nodes_.count;
  ScalarField damage("pdimpact::damage", n);
  const FamilyDamage family_damage{ScalarField("pdimpact::fiber_damage", lamina_ ? n : 0),
                                   ScalarField("pdimpact::matrix_damage", lamina_ ? n : 0),
                                   ScalarField("pdimpact::delamination", lamina_ ? n : 0)};

  auto snapshot = [&] {
    timers_.time("output", [&] {
      std::vector<output::FieldData> data;
      for (const auto& name : output_.fields) {
        if (name == "displacement") data.push_back({name, 3, to_host(u_)});
        if (name == "velocity") data.push_back({name, 3, to_host(v_)});
        if (name == "force") data.push_back({name, 3, to_host(f_)});
        if (name == "damage") {
          compute_damage(bond_data(), damage, nodes_.count);
          data.push_back({name, 1, to_host(damage)});
          if (lamina_) {
            compute_lamina_damage(*lamina_, family_damage, nodes_.count);
            data.push_back({"fiber_damage", 1, to_host(family_damage.fiber)});
            data.push_back({"matrix_damage", 1, to_host(family_damage.matrix)});
            data.push_back({"delamination", 1, to_host(family_damage.delamination)});
          }
        }
      }
      fields.write(step_, time_, data);
    });
  };
  auto record = [&] { timers_.time("output", [&] { history.row(history_row()); }); };

  log << "pdimpact run " << file_ << ": " << nodes_.count << " nodes, " << bonds_.count() / 2
      << " bonds, " << total_steps_ << " steps of " << units::format(dt_, units::kTime)
      << "; output in " << dir << "/" << std::endl;
  timers_.reset();
  Progress progress(log, total_steps_, output_.progress_interval);
  // Snapshot k of S is due at step round(k N / S): evenly spaced, the last at the final step.
  // With more snapshots than steps, one per step.
  long snapshots_due = 0;
  auto due_step = [&](long k) {
    return std::llround(static_cast<double>(k) * total_steps_ / output_.snapshots);
  };
  while (snapshots_due < output_.snapshots && due_step(snapshots_due + 1) <= step_) {
    ++snapshots_due;  // a restarted run keeps the schedule of the run it continues
  }
  Outcome outcome = Outcome::Undecided;
  if (output_.snapshots > 0) snapshot();
  record();
  while (step_ < total_steps_) {
    step();
    if (shot_) {
      shot_->update(*impactor_);
      outcome = shot_->decide(*impactor_, step_ == total_steps_);
      if (outcome != Outcome::Undecided && output_.stop_when_decided) {
        log << "shot decided at t = " << units::format(time_, units::kTime) << ": "
            << to_string(outcome) << std::endl;
        total_steps_ = step_;  // the remaining output treats this step as the last
        progress.set_total(total_steps_);
      }
    }
    const bool last = step_ == total_steps_;
    if (step_ % output_.history_interval == 0 || last) record();
    if (output_.checkpoint_interval > 0 && step_ % output_.checkpoint_interval == 0 && !last) {
      timers_.time("output", [&] { write_checkpoint(dir + "/checkpoint.h5"); });
    }
    if (output_.snapshots > 0 && snapshots_due < output_.snapshots &&
        step_ >= due_step(snapshots_due + 1)) {
      while (snapshots_due < output_.snapshots && step_ >= due_step(snapshots_due + 1)) {
        ++snapshots_due;
      }
      snapshot();
    }
    progress.update(step_, time_, last);
  }
  history.finish();

  RunSummary s;
  s.steps = step_;
  s.time = time_;
  s.wall_seconds = progress.elapsed();
  s.kinetic_energy = kinetic_energy();
  s.strain_energy = strain_energy();
  s.broken_bonds = broken_bonds();
  if (shot_) {
    s.outcome = outcome == Outcome::Undecided ? shot_->decide(*impactor_, true) : outcome;
    s.impact_velocity = shot_->impact_speed();
    s.residual_velocity = shot_->residual_velocity(*impactor_);
    s.absorbed_energy = initial_impactor_energy_ - impactor_->kinetic_energy();
    s.peak_force = shot_->peak_force();
  }
  compute_damage(bond_data(), damage, nodes_.count);
  Kokkos::parallel_reduce(
      "pdimpact::max_damage", NodeRange(0, nodes_.count),
      KOKKOS_LAMBDA(int i, double& m) { m = damage(i) > m ? damage(i) : m; },
      Kokkos::Max<double>(s.max_damage));

  std::ostringstream text;
  text << std::setprecision(10);
  text << "deck: " << file_ << "\n"
       << "title: " << title_ << "\n"
       << "nodes: " << nodes_.count << "\n"
       << "bonds: " << bonds_.count() / 2 << "\n"
       << "threads: " << ExecSpace().concurrency() << "\n"
       << "time_step_s: " << dt_ << "\n"
       << "steps: " << s.steps << "\n"
       << "end_time_s: " << s.time << "\n"
       << "wall_time_s: " << s.wall_seconds << "\n"
       << "node_steps_per_second: "
       << (s.wall_seconds > 0 ? nodes_.count * s.steps / s.wall_seconds : 0) << "\n"
       << "kinetic_energy_J: " << s.kinetic_energy << "\n"
       << "strain_energy_J: " << s.strain_energy << "\n"
       << "broken_bonds: " << s.broken_bonds << "\n"
       << "max_damage: " << s.max_damage << "\n";
  if (impactor_) {
    const RigidImpactor& m = *impactor_;
    text << "outcome: " << to_string(s.outcome) << "\n"
         << "impact_velocity_m_s: " << s.impact_velocity << "\n"
         << "residual_velocity_m_s: " << s.residual_velocity << "\n"
         << "absorbed_energy_J: " << s.absorbed_energy << "\n"
         << "residual_energy_fraction: " << m.kinetic_energy() / initial_impactor_energy_ << "\n"
         << "peak_contact_force_N: " << s.peak_force << "\n"
         << "impactor_velocity_m_s: " << m.velocity[0] << " " << m.velocity[1] << " "
         << m.velocity[2] << "\n"
         << "impactor_position_m: " << m.position[0] << " " << m.position[1] << " " << m.position[2]
         << "\n"
         << "impactor_kinetic_energy_J: " << m.kinetic_energy() << "\n";
  }
  if (lamina_) {
    const LaminaDamageSummary d = summarize_lamina_damage(*lamina_, nodes_.x, n, grid_spacing_);
    text << "broken_fiber_bonds: " << d.fiber_bonds << "\n"
         << "broken_matrix_bonds: " << d.matrix_bonds << "\n"
         << "broken_interply_bonds: " << d.interply_bonds << "\n"
         << "delaminated_area_m2: " << d.delaminated_area << "\n"
         << "projected_delaminated_area_m2: " << d.projected_delaminated_area << "\n"
         << "damage_extent_x_m: " << d.damage_extent[0] << "\n"
         << "damage_extent_y_m: " << d.damage_extent[1] << "\n"
         << "delamination_extent_x_m: " << d.delamination_extent[0] << "\n"
         << "delamination_extent_y_m: " << d.delamination_extent[1] << "\n";
  }
  if (short_range_) text << "short_range_rebuilds: " << short_range_->rebuilds() << "\n";
  for (const auto& [phase, seconds] : timers_.seconds()) {
    std::string key = phase;
    std::replace(key.begin(), key.end(), ' ', '_');
    text << "phase_" << key << "_s: " << seconds << "\n";
  }
  output::write_text_atomically(dir + "/summary.txt", text.str());
  log << "done: " << s.steps << " steps in " << std::setprecision(3) << s.wall_seconds
      << " s wall; broken bonds " << s.broken_bonds << "; summary in " << dir << "/summary.txt"
      << std::endl;
  return s;
}

}  // namespace pdimpact
