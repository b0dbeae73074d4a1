// The time loop with its output: fields, histories, summary, progress.
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "pdimpact/core/version.hpp"
#include "pdimpact/driver/progress.hpp"
#include "pdimpact/driver/run_observers.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/gather.hpp"
#include "pdimpact/solver/lamina_damage.hpp"

namespace pdimpact {
namespace {

/// How a perforation was decided, for the log.
std::string perforation_rule_words(Outcome outcome, PerforationRule rule) {
  if (outcome != Outcome::Perforation) return "";
  return rule == PerforationRule::PathClear
             ? " (its path is clear: nothing ahead of its widest section can brake it)"
             : " (its rear has passed the far face)";
}

}  // namespace

std::string Simulation::shot_state() const {
  std::ostringstream os;
  os << "moving " << (shot_->residual_velocity(*impactor_) >= 0 ? "forward" : "backward") << " at "
     << units::format(std::fabs(shot_->residual_velocity(*impactor_)), units::kVelocity) << ", "
     << (impactor_->contact_energy > 0 ? "in contact with the target"
         : shot_->touched()            ? "free of the target"
                                       : "not yet at the target")
     << ", its rear " << units::format(shot_->distance_to_exit(*impactor_), units::kLength)
     << " before the exit plane";
  return os.str();
}

bool Simulation::impactor_path_clear() const {
  const ShotTracker::PathRegion region = shot_->path_region(*impactor_);
  const int n = nodes_.owned;
  PathBlockers b = count_path_blockers(region, y_, v_, ScalarField(), n);
  if (b.slower > 0 || b.faster == 0) return b.slower == 0;
  ScalarField damage("pdimpact::damage", n);  // nodes ahead fly faster: fragments?
  compute_damage(damage);
  b = count_path_blockers(region, y_, v_, damage, n);
  return b.slower == 0 && b.faster == 0;
}

bool Simulation::extend_undecided_shot(std::ostream* log) {
  if (!shot_ || total_steps_ >= max_steps_) return false;
  total_steps_ = std::min(max_steps_, total_steps_ + extension_chunk_);
  if (log) {
    *log << "shot undecided at t = " << units::format(time_, units::kTime) << " (" << shot_state()
         << "): running on to t = " << units::format(total_steps_ * dt_, units::kTime) << std::endl;
  }
  return true;
}

output::MeshData Simulation::output_mesh() const {
  const int global = global_nodes_;
  auto block = [&](const auto& field) { return collect_nodes(field, partition_, global); };
  // Material ids: the laminae's, then (a mixed deck) the PMB materials' after them.
  IndexField material = nodes_.material;
  if (pmb_part_) {
    material = IndexField("pdimpact::output_material", nodes_.count);
    const auto from = nodes_.material, layer = nodes_.layer;
    const int shift = static_cast<int>(laminae_.size());
    Kokkos::parallel_for(
        "pdimpact::output_material", NodeRange(0, nodes_.count),
        KOKKOS_LAMBDA(int i) { material(i) = from(i) + (layer(i) < 0 ? shift : 0); });
  }
  IndexField stored("pdimpact::output_stored_bonds", nodes_.owned);
  auto count_bonds = [&](const BondList& list) {
    const auto offsets = list.offsets;
    Kokkos::parallel_for(
        "pdimpact::output_stored_bonds", NodeRange(0, nodes_.owned),
        KOKKOS_LAMBDA(int i) { stored(i) += static_cast<int>(offsets(i + 1) - offsets(i)); });
  };
  count_bonds(bonds_);
  if (pmb_part_) count_bonds(pmb_part_->bonds);
  output::MeshData mesh{global,
                        block(nodes_.x),
                        block(nodes_.volume),
                        block(material),
                        block(nodes_.region),
                        block(properties_.stiffness),
                        block(properties_.critical_stretch),
                        block(stored),
                        {},
                        {}};
  if (lamina_) {
    for (const auto& lamina : laminae_) mesh.material_names.push_back(lamina.name);
  }
  if (!lamina_ || pmb_part_) {
    for (const auto& m : materials_) mesh.material_names.push_back(m.name);
  }
  for (const auto& region : regions_) mesh.region_names.push_back(region.name);
  return mesh;
}

RunSummary Simulation::run(std::ostream& log) {
  // Every rank runs the loop and writes its block of each snapshot (parallel HDF5, global node
  // order); rank 0 writes the index, histories and summary.
  const bool writer = comm::root();
  const std::string dir = output_.directory;
  const int global = global_nodes_;
  if (writer) {
    output::remove_previous_output(dir);
    output::make_directory(dir);
    output::write_text_atomically(
        dir + "/deck_as_run.xml",
        "<!-- " + file_ + " as run by pdimpact " + version() + " -->\n" + deck_xml_);
  }
  const int n = nodes_.owned;

  log << "pdimpact run " << file_ << ": " << global << " nodes, "
      << (global_stored_bonds_ + global_pmb_bonds_) / 2 << " bonds, " << total_steps_
      << " steps of " << units::format(dt_, units::kTime) << "; output in " << dir << "/";
  if (comm::size() > 1) {
    log << " (" << comm::size() << " MPI ranks x " << ExecSpace().concurrency() << " threads)";
  }
  log << std::endl;
  for (const auto& w : warnings_) log << "warning: " << w << std::endl;
  if (const std::string w = output_size_warning(); !w.empty()) {
    log << "warning: " << w << std::endl;
  }
  // A restarted run that had been extended goes on to the same extended end (before the
  // progress and snapshot schedules, which follow the end).
  while (shot_ && step_ > total_steps_ && extend_undecided_shot(nullptr)) {
  }
  timers_.reset();
  const long first_step = step_;
  if (earlier_wall_seconds_ < 0) {
    log << "warning: the checkpoint does not record the wall time before it (written by an "
        << "older pdimpact): wall_time_s counts from the restart" << std::endl;
  }
  run_timer_.reset();
  Progress progress(log, step_, total_steps_, output_.progress_interval,
                    shot_ && output_.stop_when_decided);
  std::function<std::string()> impactor_speed;  // for the progress lines of a shot
  if (shot_) {
    impactor_speed = [&] {
      return "impactor " + units::format(shot_->residual_velocity(*impactor_), units::kVelocity);
    };
  }
  // History, checkpoints and snapshots, told of each step in this order.
  HistoryObserver history(*this, dir, output_.history_interval);
  CheckpointObserver checkpoints(*this, dir, output_.checkpoint_interval);
  SnapshotObserver snapshots(*this, dir);
  RunObserver* const observers[] = {&history, &checkpoints, &snapshots};
  Outcome outcome = Outcome::Undecided;
  PerforationRule rule = PerforationRule::None;
  bool extended = total_steps_ > end_steps_ && shot_;
  for (RunObserver* o : observers) o->start();
  while (step_ < total_steps_) {
    step();
    if (shot_) {
      shot_->update(*impactor_);
      const bool clear = shot_->may_clear(*impactor_) && impactor_path_clear();
      outcome = shot_->decide(*impactor_, step_ == total_steps_, clear, &rule);
      if (outcome == Outcome::Undecided && step_ == total_steps_ && extend_undecided_shot(&log)) {
        extended = true;
        progress.set_total(total_steps_);
      }
      if (outcome != Outcome::Undecided && output_.stop_when_decided) {
        log << "shot decided at t = " << units::format(time_, units::kTime) << ": "
            << to_string(outcome) << perforation_rule_words(outcome, rule) << std::endl;
        total_steps_ = step_;  // the remaining output treats this step as the last
        progress.set_total(total_steps_);
      }
    }
    const bool last = step_ == total_steps_;
    const StepEvent event{step_, total_steps_, last, extended};
    for (RunObserver* o : observers) o->after_step(event);
    progress.update(step_, time_, last, impactor_speed);
  }
  if (shot_ && outcome == Outcome::Undecided) {
    log << "warning: the shot is undecided at t = " << units::format(time_, units::kTime) << " ("
        << shot_state() << "); it does not count for a ballistic limit. Raise End Time or "
        << "Solver/Maximum Extension" << std::endl;
  }
  for (RunObserver* o : observers) o->finish();
  const std::int64_t halo_doubles = comm::sum(partition_.halo.doubles_sent());
  const std::int64_t ghosts = comm::sum(static_cast<std::int64_t>(partition_.ghosts()));

  RunSummary s;
  s.steps = step_;
  s.time = time_;
  s.kinetic_energy = kinetic_energy();
  s.strain_energy = strain_energy();
  s.broken_bonds = broken_bonds();
  if (shot_) {
    s.outcome = outcome;
    s.impact_velocity = shot_->impact_speed();
    s.residual_velocity = shot_->residual_velocity(*impactor_);
    s.absorbed_energy = initial_impactor_energy_ - impactor_->kinetic_energy();
    s.peak_force = shot_->peak_force();
    s.perforation_rule = outcome == Outcome::Perforation ? rule : PerforationRule::None;
  }
  ScalarField damage("pdimpact::damage", n);
  compute_damage(damage);
  Kokkos::parallel_reduce(
      "pdimpact::max_damage", NodeRange(0, n),
      KOKKOS_LAMBDA(int i, double& m) { m = damage(i) > m ? damage(i) : m; },
      Kokkos::Max<double>(s.max_damage));
  s.max_damage = comm::max(s.max_damage);
  const double wall_here = comm::max(progress.elapsed());  // this process's, the slowest rank's
  s.wall_seconds = std::max(earlier_wall_seconds_, 0.0) + wall_here;
  const long steps_here = s.steps - first_step;

  std::ostringstream text;
  text << std::setprecision(10);
  text << "code_version: " << version() << "\n"
       << "deck: " << file_ << " (as run, with all defaults and includes: deck_as_run.xml)\n"
       << "title: " << title_ << "\n"
       << "nodes: " << global << "\n"
       << "bonds: " << (global_stored_bonds_ + global_pmb_bonds_) / 2 << "\n"
       << "ranks: " << comm::size() << "\n"
       << "threads: " << ExecSpace().concurrency() << "\n"
       << "time_step_s: " << dt_ << "\n"
       << "steps: " << s.steps << "\n"
       << "end_time_s: " << s.time << "\n"
       << "wall_time_s: " << s.wall_seconds << "\n";
  if (first_step > 0) {
    text << "restarted_at_step: " << first_step << "\n"
         << "wall_time_since_restart_s: " << wall_here << "\n";
  }
  text << "node_steps_per_second: "
       << (wall_here > 0 ? static_cast<double>(global) * steps_here / wall_here : 0) << "\n"
       << "ghost_nodes: " << ghosts << "\n"
       << "halo_doubles_per_step: " << (steps_here > 0 ? halo_doubles / steps_here : 0) << "\n"
       << "kinetic_energy_J: " << s.kinetic_energy << "\n"
       << "strain_energy_J: " << s.strain_energy << "\n"
       << "broken_bonds: " << s.broken_bonds << "\n"
       << "max_damage: " << s.max_damage << "\n";
  if (impactor_) {
    const RigidImpactor& m = *impactor_;
    text << "outcome: " << to_string(s.outcome) << "\n";
    if (s.perforation_rule != PerforationRule::None) {
      text << "perforation_rule: "
           << (s.perforation_rule == PerforationRule::PathClear ? "path_clear"
                                                                : "rear_past_far_face")
           << "\n";
    }
    text << "impact_velocity_m_s: " << s.impact_velocity << "\n"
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
         << "delamination_extent_y_m: " << d.delamination_extent[1] << "\n"
         << "fiber_damage_extent_x_m: " << d.fiber_extent[0] << "\n"
         << "fiber_damage_extent_y_m: " << d.fiber_extent[1] << "\n"
         << "matrix_damage_extent_x_m: " << d.matrix_extent[0] << "\n"
         << "matrix_damage_extent_y_m: " << d.matrix_extent[1] << "\n";
    if (lamina_->bondline_bonds > 0) {
      text << "broken_bondline_bonds: " << d.bondline_bonds << "\n"
           << "disbonded_area_m2: " << d.disbonded_area << "\n"
           << "disbond_extent_x_m: " << d.disbond_extent[0] << "\n"
           << "disbond_extent_y_m: " << d.disbond_extent[1] << "\n";
    }
  }
  if (short_range_) text << "short_range_rebuilds: " << short_range_->rebuilds() << "\n";
  for (const auto& [phase, seconds] : timers_.seconds()) {  // rank 0's
    std::string key = phase;
    std::replace(key.begin(), key.end(), ' ', '_');
    text << "phase_" << key << "_s: " << seconds << "\n";
  }
  if (writer) output::write_text_atomically(dir + "/summary.txt", text.str());
  log << "done: " << steps_here << " steps in " << std::setprecision(3) << wall_here << " s wall"
      << (first_step > 0 ? " from the restart at step " + std::to_string(first_step) : "")
      << "; broken bonds " << s.broken_bonds << "; summary in " << dir << "/summary.txt"
      << std::endl;
  if (shot_) {
    constexpr double kFoot = 0.3048;
    log << "outcome: " << to_string(s.outcome) << "; impactor at " << std::setprecision(4)
        << s.residual_velocity << " m/s (" << s.residual_velocity / kFoot
        << " ft/s) along its flight, impact " << s.impact_velocity << " m/s ("
        << s.impact_velocity / kFoot << " ft/s)" << std::endl;
  }
  if (output_.snapshots > 0 || output_.snapshot_interval > 0) {
    log << "fields: open " << dir << "/fields.xdmf" << (impactor_ ? " and impactor.xdmf" : "")
        << " in ParaView" << std::endl;
  }
  return s;
}

}  // namespace pdimpact
