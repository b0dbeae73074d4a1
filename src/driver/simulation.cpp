#include "pdimpact/driver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "pdimpact/core/error.hpp"
#include "pdimpact/family/bond_filter.hpp"
#include "pdimpact/input/deck_fingerprint.hpp"
#include "pdimpact/material/strength_scatter.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/local_lattice_model.hpp"
#include "pdimpact/parallel/local_model.hpp"
#include "pdimpact/setup/bond_filter_input.hpp"
#include "pdimpact/setup/boundary_condition_input.hpp"
#include "pdimpact/setup/impactor_input.hpp"
#include "pdimpact/setup/memory_estimate.hpp"
#include "pdimpact/setup/model_description.hpp"
#include "pdimpact/setup/node_set_input.hpp"
#include "pdimpact/setup/output_input.hpp"
#include "pdimpact/setup/short_range_input.hpp"
#include "pdimpact/setup/strength_scatter_input.hpp"
#include "pdimpact/setup/time_control_input.hpp"
#include "pdimpact/solver/integrator.hpp"
#include "pdimpact/solver/lamina_bond_model.hpp"
#include "pdimpact/solver/lamina_forces.hpp"
#include "pdimpact/solver/pmb_model.hpp"

namespace pdimpact {

Simulation::Simulation(const input::Deck& deck)
    : file_(deck.file()),
      physics_fingerprint_(input::deck_fingerprint(deck.list())),
      deck_xml_(deck.to_xml()) {
  const input::Section root = deck.root();
  ModelDescription model = describe_model(root);
  title_ = std::move(model.title);
  grid_spacing_ = model.grid_spacing;
  horizon_ = model.horizon;
  materials_ = std::move(model.materials);
  laminae_ = std::move(model.laminae);
  laminates_ = std::move(model.laminates);
  regions_ = std::move(model.regions);
  warnings_ = std::move(model.warnings);
  memory_estimate_ = model.memory_estimate;
  memory_limit_ = model.memory_limit;
  const bool any_laminate = model.any_laminate, any_pmb = model.any_pmb;
  check_regions(regions_, file_);
  if (builds_local_part(regions_)) {
    build_local_part();
  } else {
    nodes_ = generate_nodes(regions_, file_);
    bonds_ = build_bond_list(nodes_.x, horizon_);
  }
  apply_bond_filters(root.sublist("Bond Filters"));
  if (any_laminate) {
    PartExchange exchange;
    if (local_setup_) {
      exchange.max = [](std::vector<double>& values) {
        const std::vector<double> all = comm::all_gather(values);
        for (std::size_t k = 0; k < all.size(); ++k) {
          values[k % values.size()] = std::max(values[k % values.size()], all[k]);
        }
      };
      exchange.ghosts = [this](const ScalarField& field) { partition_.halo.exchange(field); };
    }
    lamina_ = build_lamina_model(nodes_, bonds_, regions_, laminae_, horizon_, file_, exchange);
    set_interply_reference(*lamina_, nodes_.x, nodes_.volume, nodes_.owned, partition_.halo);
    if (any_pmb) pmb_part_ = build_pmb_part(nodes_, bonds_, materials_, regions_, horizon_);
    bonds_ = lamina_->bonds;
    properties_ = lamina_properties(nodes_, *lamina_, laminae_, regions_);
    if (pmb_part_) {
      merge_pmb_properties(properties_, *pmb_part_, nodes_);
      fit_noodle_spacing();
    }
  } else {
    properties_ = assign_properties(nodes_, bonds_, materials_, regions_, horizon_);
  }

  const input::Section sets = root.sublist("Node Sets");
  for (const auto& name : sets.sublist_names()) {
    node_sets_.push_back(
        select_nodes(name, read_shape(sets.sublist(name)), nodes_, node_set_tolerance()));
  }
  const input::Section bcs = root.sublist("Boundary Conditions");
  for (const auto& name : bcs.sublist_names()) {
    conditions_.push_back(read_boundary_condition(bcs.sublist(name), node_sets_));
    if (conditions_.back().type == BoundaryCondition::Type::NoFailure) {
      if (!lamina_) bcs.sublist(name).fail("Type", "No Failure applies to laminate regions only");
      disable_failure(*lamina_, set_with_ghosts(sets, conditions_.back().node_set), nodes_.count);
    }
    if (conditions_.back().type == BoundaryCondition::Type::Delaminated) {
      if (!lamina_) bcs.sublist(name).fail("Type", "Delaminated applies to laminate regions only");
      const auto& set = node_sets_[conditions_.back().node_set];
      const std::int64_t cut =
          delaminate(*lamina_, set_with_ghosts(sets, conditions_.back().node_set), nodes_.count);
      if (comm::max(cut > 0 ? 1 : 0) == 0) {
        bcs.sublist(name).fail("Node Set", "node set '" + set.name +
                                               "' holds no interply bond (both ends in the set) "
                                               "to delaminate");
      }
    }
  }
  if (root.has_sublist("Strength Scatter")) {
    const StrengthScatter scatter = read_strength_scatter(root.sublist("Strength Scatter"));
    if (lamina_) {
      scatter_failure_strains(*lamina_, nodes_.global_id, nodes_.count, scatter);
      if (pmb_part_) {
        scatter_critical_stretch(pmb_part_->constants.critical_stretch, nodes_.global_id,
                                 nodes_.count, scatter);
      }
    } else {
      scatter_critical_stretch(properties_.critical_stretch, nodes_.global_id, nodes_.count,
                               scatter);
    }
  }
  distribute();
  assemble_bond_models();

  const input::Section solver = root.sublist("Solver");
  output_ = read_output_settings(root.sublist("Output"), solver, file_);

  const int n = nodes_.count;
  u_ = VectorField("pdimpact::u", n);
  v_ = VectorField("pdimpact::v", n);
  y_ = VectorField("pdimpact::y", n);
  f_ = VectorField("pdimpact::f", n);
  Kokkos::deep_copy(y_, nodes_.x);
  if (lamina_) {  // for the breakage count (compute_lamina_forces)
    y_previous_ = VectorField("pdimpact::y_previous", n);
    Kokkos::deep_copy(y_previous_, nodes_.x);
  }

  double contact_spring = 0;
  contact_substeps_ = solver.integer("Contact Substeps");
  if (root.has_sublist("Impactor")) {
    impactor_ = read_impactor(root.sublist("Impactor"), node_stiffness());
    // With substeps the spring is the substep's to satisfy, not the step's.
    contact_spring = contact_substeps_ > 1 ? 0.0 : impactor_->contact_stiffness;
  } else if (contact_substeps_ > 1) {
    solver.fail("Contact Substeps", "needs an Impactor (it integrates the impactor's contact)");
  }
  double short_range_stiffness = 0;
  if (root.has_sublist("Short-Range Forces")) {
    ScalarField spacing("pdimpact::node_spacing", n);
    auto host = Kokkos::create_mirror_view(spacing);
    auto region = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes_.region);
    for (int i = 0; i < n; ++i) {
      const auto& h = regions_[region(i)].spacing;
      host(i) = std::min({h[0], h[1], h[2]});
    }
    Kokkos::deep_copy(spacing, host);
    short_range_.emplace(read_short_range(root.sublist("Short-Range Forces")), spacing,
                         properties_.stiffness, nodes_.volume, nodes_.global_id, nodes_.owned);
    short_range_stiffness = short_range_->stable_step_stiffness();
  }
  const double interply_inertia = solver.real("Interply Inertia");
  if (interply_inertia > 0) {
    if (!lamina_ || !lamina_->has_interply) {
      solver.fail("Interply Inertia",
                  "needs a laminate region with bonded layers (interply pairs); this deck has "
                  "none, so give 0");
    }
    if (solver.text("Stable Step") != "Highest Mode") {
      solver.fail("Interply Inertia",
                  "needs Stable Step = Highest Mode (Silling-Askari's bound does not know the "
                  "added mass)");
    }
    try {
      inertia_.emplace(*lamina_, properties_.density, nodes_.volume, free_components(),
                       interply_inertia);
    } catch (const std::invalid_argument& e) {
      solver.fail("Interply Inertia", e.what());
    }
    a_ = VectorField("pdimpact::a", n);
  }
  find_stable_step(solver, contact_spring, short_range_stiffness);
  if (!std::isfinite(stable_dt_)) {
    solver.fail("Time Step",
                "no node has a bond, so there is no stable time step; is the horizon "
                "larger than the grid spacing?");
  }
  if (!(stable_dt_ > 0)) {
    root.fail("Materials", "the stable time step is " + units::format(stable_dt_, units::kTime) +
                               ": a density, modulus or contact stiffness is degenerate (too "
                               "small or too large to compute with)");
  }
  const TimeControl time =
      read_time_control(solver, stable_dt_, impactor_.has_value(), output_.stop_when_decided);
  safety_factor_ = time.safety_factor;
  dt_ = time.dt;
  total_steps_ = time.total_steps;
  if (contact_substeps_ > 1) {
    // Impulse multiple time stepping resonates where the spring's period nears the step: in a
    // chain of bonds at the Safety Factor s of their bound, with a spring on every node, two
    // substeps stay stable to omega dt = 2.45, 2.05, 1.70, 1.25 at s = 0.5, 0.7, 0.8, 0.9
    // (perf/README.md); 2.5 sqrt(1 - s^2) keeps 10 % from that.
    contact_step_ = contact_spring_step();
    const double omega_dt = 2 * dt_ / contact_step_;
    const double limit = 2.5 * std::sqrt(1 - safety_factor_ * safety_factor_);
    if (omega_dt > limit) {
      solver.fail("Contact Substeps",
                  "the contact spring's omega dt = " + std::to_string(omega_dt) + " at the step " +
                      units::format(dt_, units::kTime) + " exceeds " + std::to_string(limit) +
                      " (2.5 sqrt(1 - s^2), s the Safety Factor), where substeps resonate; "
                      "lower Impactor/Contact Stiffness Factor or the Safety Factor, or give 1");
    }
    f_contact_ = VectorField("pdimpact::f_contact", n);
    if (inertia_) a_contact_ = VectorField("pdimpact::a_contact", n);
  }

  for (const auto& bc : conditions_) {
    if (bc.type == BoundaryCondition::Type::InitialVelocity) {
      apply_initial_velocity(bc, node_sets_[bc.node_set], nodes_.x, v_);
    }
  }
  if (lamina_ && lamina_->has_rate) {
    try {
      viscous_.emplace(*lamina_, properties_.density, nodes_.volume, free_components(), dt_);
    } catch (const std::invalid_argument& e) {
      const auto slowest = std::max_element(laminae_.begin(), laminae_.end(),
                                            [](const LaminaMaterial& a, const LaminaMaterial& b) {
                                              return a.rate_time < b.rate_time;
                                            });
      throw InputError(file_, "Materials/" + slowest->name + "/Rate Time",
                       std::string(e.what()) + " at the time step " +
                           units::format(dt_, units::kTime) + "; lower the Rate Time");
    }
  }
  assemble_force_terms();
  apply_constraints(0.0);
  compute_forces();
  if (contact_term_) compute_contact();
  if (impactor_) {
    check_impactor_path(root.sublist("Impactor"), std::max(time.max_steps, total_steps_) * dt_);
    shot_.emplace(*impactor_, nodes_.x, grid_spacing_, solver.boolean("Rebound At Reversal"),
                  solver.real("Rest Speed Fraction"),
                  solver.boolean("Perforation When Path Clear"));
    initial_impactor_energy_ = impactor_->kinetic_energy();
    end_steps_ = total_steps_;
    extension_chunk_ = time.extension_chunk;
    max_steps_ = time.max_steps;
  }
}

IndexField Simulation::set_with_ghosts(const input::Section& sets, int set) const {
  if (!local_setup_) return node_sets_[set].nodes;  // the whole model is still here
  Nodes every_row = nodes_;
  every_row.owned = nodes_.count;
  const std::string& name = node_sets_[set].name;
  return select_nodes(name, read_shape(sets.sublist(name)), every_row, node_set_tolerance()).nodes;
}

void Simulation::fit_noodle_spacing() {
  // A noodle node sits closer to the laminates' nodes than their lattice spacings; its spacing
  // (the short-range contact distance's scale) must not exceed that, or the reference state
  // would repel.
  const auto region = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes_.region);
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), pmb_part_->bonds.offsets);
  const auto inv_length =
      Kokkos::create_mirror_view_and_copy(HostSpace(), pmb_part_->bonds.inv_length);
  std::vector<double> nearest(regions_.size(), 1e300);
  for (int i = 0; i < nodes_.count; ++i) {
    if (!regions_[region(i)].is_noodle()) continue;
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      nearest[region(i)] = std::min(nearest[region(i)], 1 / inv_length(b));
    }
  }
  for (std::size_t r = 0; r < regions_.size(); ++r) {
    if (!regions_[r].is_noodle()) continue;
    for (int d = 1; d < 3; ++d)
      regions_[r].spacing[d] = std::min(regions_[r].spacing[d], nearest[r]);
  }
}

void Simulation::build_local_part() {
  LocalLatticeModel part =
      build_local_lattice_model(regions_, horizon_, comm::size(), comm::rank());
  nodes_ = std::move(part.nodes);
  bonds_ = std::move(part.bonds);
  partition_ = std::move(part.partition);
  global_nodes_ = static_cast<int>(part.global_nodes);
  local_setup_ = true;
}

void Simulation::apply_bond_filters(const input::Section& list) {
  const std::vector<BondFilter> filters = read_bond_filters(list);
  std::vector<std::int64_t> cut;
  bonds_ = remove_filtered_bonds(bonds_, nodes_.x, filters, cut);
  for (auto& c : cut) c = (local_setup_ ? comm::sum(c) : c) / 2;  // stored at both ends
  for (std::size_t k = 0; k < filters.size(); ++k) {
    if (cut[k] == 0) {
      list.sublist(filters[k].name)
          .fail("Corner",
                "the filter cuts no bond: the rectangle must cross the body (between nodes less "
                "than a horizon apart)");
    }
    filter_cuts_.emplace_back(filters[k].name, cut[k]);
  }
}

void Simulation::check_impactor_path(const input::Section& impactor, double longest_time) {
  impactor_path_ = survey_impactor_path(*impactor_, nodes_.x, nodes_.owned);
  const ImpactorPath& path = impactor_path_;
  if (path.nodes_inside > 0) {
    impactor.fail(
        "Position",
        "the impactor overlaps the target at t = 0: " + std::to_string(path.nodes_inside) +
            " nodes lie inside it, the deepest by " + units::format(path.deepest, units::kLength) +
            "; move it back from the target");
  }
  if (path.moving && path.nodes_ahead == 0) {  // at rest, it may be struck by a moving target
    impactor.fail("Velocity", "the impactor misses the target: no node lies in the " +
                                  units::format(path.sweep_radius, units::kLength) +
                                  " radius tube it sweeps from its Position along its Velocity; "
                                  "aim it at the target");
  }
  if (path.moving && path.distance_to_target > path.speed * longest_time) {
    impactor.fail("Position",
                  "at " + units::format(path.speed, units::kVelocity) + " the impactor flies " +
                      units::format(path.distance_to_target, units::kLength) +
                      " before it can touch the target, more than the " +
                      units::format(path.speed * longest_time, units::kLength) +
                      " it covers in the run's " + units::format(longest_time, units::kTime) +
                      " (End Time and any Maximum Extension); move it closer");
  }
  // Contact acts on the nodes inside the impactor at the end of a step: one that crossed more
  // than a node spacing per step would pass through layers of nodes between two checks.
  double spacing = grid_spacing_;
  for (const auto& r : regions_) {
    for (double h : r.spacing) {
      if (h > 0) spacing = std::min(spacing, h);
    }
  }
  if (path.speed * dt_ > spacing) {
    impactor.fail("Velocity",
                  "at " + units::format(path.speed, units::kVelocity) + " the impactor moves " +
                      units::format(path.speed * dt_, units::kLength) + " a step of " +
                      units::format(dt_, units::kTime) + ", more than the smallest node spacing " +
                      units::format(spacing, units::kLength) +
                      ", so contact would miss the nodes between steps; set "
                      "Solver/Time Step below " +
                      units::format(spacing / path.speed, units::kTime));
  }
}

void Simulation::distribute() {
  const int ranks = comm::size();
  if (local_setup_) {
    number_owned_bonds(partition_, bonds_, global_nodes_);  // after the bond filters
    global_stored_bonds_ = comm::sum(bonds_.count());
  } else {
    global_nodes_ = nodes_.count;
    global_stored_bonds_ = bonds_.count();
    if (pmb_part_) global_pmb_bonds_ = pmb_part_->bonds.count();
    partition_ = make_partition(nodes_.x, bonds_, ranks, comm::rank(),
                                pmb_part_ ? &pmb_part_->bonds : nullptr);
    if (pmb_part_) pmb_bond_rows_ = owned_bond_rows(pmb_part_->bonds, partition_);
  }
  // Ghost copies cost an exchange per step each: beyond a few per owned node the ranks would
  // mostly communicate.
  constexpr double kMostGhostsPerNode = 2.0;
  const double ratio =
      partition_.owned > 0 ? static_cast<double>(partition_.ghosts()) / partition_.owned : 1e300;
  const double worst = comm::max(ratio);
  if (worst > kMostGhostsPerNode) {
    std::ostringstream os;
    os << std::setprecision(3) << "the model's " << global_nodes_ << " nodes on " << ranks
       << " MPI ranks leave a rank with ";
    if (worst > 1e299) {
      os << "no nodes";
    } else {
      os << worst << " ghost copies per owned node";
    }
    os << " (at most " << kMostGhostsPerNode
       << " are sensible: beyond that the ranks mostly exchange halos); run with fewer ranks";
    throw InputError(file_, "", os.str());
  }
  if (local_setup_) {
    // Ghosts have no bonds here, so their calibrated constants come from their owners.
    for (const auto& field :
         {properties_.density, properties_.stiffness, properties_.critical_stretch}) {
      partition_.halo.exchange(field);
    }
    return;
  }
  if (ranks == 1) return;
  nodes_ = local_nodes(nodes_, partition_);
  if (lamina_) {
    lamina_ = local_lamina_model(*lamina_, partition_, nodes_.global_id);
    bonds_ = lamina_->bonds;
  } else {
    bonds_ = local_bonds(bonds_, partition_);
  }
  properties_ = local_properties(properties_, partition_);
  if (pmb_part_) {
    pmb_part_->bonds = local_bonds(pmb_part_->bonds, partition_, pmb_bond_rows_);
    pmb_part_->constants = local_properties(pmb_part_->constants, partition_);
  }
  for (auto& set : node_sets_) set = local_node_set(set, partition_);
}

void Simulation::assemble_bond_models() {
  if (lamina_) {
    bond_models_.push_back(std::make_unique<LaminaBondModel>(*lamina_));
  } else {
    bond_models_.push_back(
        std::make_unique<PmbModel>(bonds_, properties_.stiffness, properties_.critical_stretch));
  }
  checkpoint_rows_.push_back({"", nullptr, global_stored_bonds_});
  if (pmb_part_) {
    bond_models_.push_back(std::make_unique<PmbModel>(
        pmb_part_->bonds, pmb_part_->constants.stiffness, pmb_part_->constants.critical_stretch));
    checkpoint_rows_.push_back({"pmb_", &pmb_bond_rows_, global_pmb_bonds_});
  }
}

void Simulation::assemble_force_terms() {
  const bool body_forces = std::any_of(
      conditions_.begin(), conditions_.end(),
      [](const BoundaryCondition& bc) { return bc.type == BoundaryCondition::Type::BodyForce; });
  if (body_forces) force_terms_.push_back(std::make_unique<BodyForces>(conditions_, node_sets_));
  if (short_range_) force_terms_.push_back(std::make_unique<ShortRangeTerm>(*short_range_));
  if (impactor_ && contact_substeps_ > 1) {
    contact_term_ = std::make_unique<ImpactorContact>(*impactor_);
  } else if (impactor_) {
    force_terms_.push_back(std::make_unique<ImpactorContact>(*impactor_));
  }
}

BondModelInput Simulation::bond_model_input() const {
  return BondModelInput{nodes_.x, y_, y_previous_, nodes_.volume, nodes_.owned, &partition_.halo};
}

BondKernelData Simulation::bond_data() const {
  return BondKernelData{y_,
                        nodes_.volume,
                        properties_.stiffness,
                        properties_.critical_stretch,
                        bonds_.offsets,
                        bonds_.neighbors,
                        bonds_.inv_length,
                        bonds_.broken,
                        FlagField()};
}

void Simulation::compute_bond_forces() {
  const BondModelInput in = bond_model_input();
  for (std::size_t k = 0; k < bond_models_.size(); ++k) {
    bond_models_[k]->compute_forces(in, f_, k > 0);
  }
}

void Simulation::compute_forces() {
  a_current_ = false;
  timers_.time("halo exchange", [&] { partition_.halo.exchange(y_); });
  timers_.time("bond forces", [&] { compute_bond_forces(); });
  // Pairs that softened or broke leave the added mass; its kinetic energy there is released.
  if (inertia_) inertia_->update_links(v_, lamina_->breakage_energy);
  const ForceInput in{y_, v_, nodes_.volume, nodes_.global_id, nodes_.owned, time_};
  for (const auto& term : force_terms_) timers_.time(term->phase(), [&] { term->add(in, f_); });
}

void Simulation::compute_contact() {
  timers_.time(contact_term_->phase(), [&] {
    Kokkos::deep_copy(f_contact_, 0.0);
    const ForceInput in{y_, v_, nodes_.volume, nodes_.global_id, nodes_.owned, time_};
    contact_term_->add(in, f_contact_);
  });
}

void Simulation::kick_contact(double h) {
  if (impactor_->contact_energy == 0) return;  // no node inside: the force is zero everywhere
  timers_.time("integration", [&] {
    if (!inertia_) {
      half_kick(v_, f_contact_, properties_.density, h, nodes_.owned);
      return;
    }
    inertia_->solve(f_contact_, a_contact_);
    add_scaled(v_, a_contact_, h, nodes_.owned);
  });
  kick_impactor(h);
}

double Simulation::contact_spring_step() const {
  const double k = impactor_->contact_stiffness;
  const ScalarField density = properties_.density, volume = nodes_.volume;
  double low = std::numeric_limits<double>::infinity();
  Kokkos::parallel_reduce(
      "pdimpact::contact_spring_step", NodeRange(0, nodes_.owned),
      KOKKOS_LAMBDA(int i, double& least) {
        const double m = density(i) * volume(i);  // (the added mass only lengthens it)
        const double step = m > 0 && k > 0 ? 2 * sqrt_(m / k) : least;
        least = step < least ? step : least;
      },
      Kokkos::Min<double>(low));
  return comm::min(low);
}

void Simulation::kick_impactor(double h) {
  if (!impactor_) return;
  for (int d = 0; d < 3; ++d) impactor_->velocity[d] += h * impactor_->force[d] / impactor_->mass;
}

void Simulation::apply_constraints(double time) {
  timers_.time("boundary conditions", [&] {
    for (const auto& bc : conditions_) {
      if (bc.constrains_velocity())
        apply_velocity_constraint(bc, node_sets_[bc.node_set], v_, time);
    }
  });
}

void Simulation::kick(double h) {
  timers_.time("integration", [&] {
    if (!inertia_) {
      half_kick(v_, f_, properties_.density, h, nodes_.owned);
      return;
    }
    if (!a_current_) inertia_->solve(f_, a_);
    a_current_ = true;
    add_scaled(v_, a_, h, nodes_.owned);
  });
}

void Simulation::step_with_contact_substeps() {
  const int n = nodes_.owned;
  const double h = dt_ / contact_substeps_;
  kick(0.5 * dt_);  // the forces but the contact's
  timers_.time("integration", [&] {
    if (lamina_) Kokkos::deep_copy(y_previous_, y_);
  });
  for (int s = 0; s < contact_substeps_; ++s) {
    kick_contact(0.5 * h);
    apply_constraints(time_ + (s + 0.5) * h);
    timers_.time("integration", [&] { drift(u_, y_, nodes_.x, v_, h, n); });
    for (int d = 0; d < 3; ++d) impactor_->position[d] += h * impactor_->velocity[d];
    compute_contact();
    kick_contact(0.5 * h);
  }
  time_ += dt_;
  ++step_;
  compute_forces();
  kick(0.5 * dt_);
  apply_constraints(time_);
}

void Simulation::step() {
  if (contact_substeps_ > 1) {
    step_with_contact_substeps();
  } else {
    step_with_one_kick();
  }
  if (!viscous_) return;
  timers_.time("rate term", [&] {
    // The substep acts with the lumped mass; what it takes from the added mass's kinetic
    // energy is dissipated too.
    const double added = inertia_ ? inertia_->added_kinetic_energy(v_) : 0.0;
    viscous_->apply(y_, v_, partition_.halo);
    if (inertia_) {
      viscous_->set_dissipated(viscous_->dissipated() + added - inertia_->added_kinetic_energy(v_));
    }
  });
}

void Simulation::step_with_one_kick() {
  const int n = nodes_.owned;
  kick(0.5 * dt_);
  kick_impactor(0.5 * dt_);
  apply_constraints(time_ + 0.5 * dt_);
  timers_.time("integration", [&] {
    if (lamina_) Kokkos::deep_copy(y_previous_, y_);
    drift(u_, y_, nodes_.x, v_, dt_, n);
  });
  if (impactor_) {
    for (int d = 0; d < 3; ++d) impactor_->position[d] += dt_ * impactor_->velocity[d];
  }
  time_ += dt_;
  ++step_;
  compute_forces();
  kick(0.5 * dt_);
  kick_impactor(0.5 * dt_);
  apply_constraints(time_);
}

double Simulation::viscous_dissipation() const {
  return viscous_ ? comm::sum(viscous_->dissipated()) : 0.0;
}

double Simulation::breakage_dissipation() const {
  if (!lamina_) return 0.0;
  const ScalarField energy = lamina_->breakage_energy;
  double local = 0;
  Kokkos::parallel_reduce(
      "pdimpact::breakage_dissipation", NodeRange(0, nodes_.owned),
      KOKKOS_LAMBDA(int i, double& sum) { sum += energy(i); }, local);
  return comm::sum(local + lamina_->breakage_energy_before);
}

VectorField Simulation::free_components() const {
  VectorField free("pdimpact::free_components", nodes_.count);
  Kokkos::deep_copy(free, 1.0);
  for (const auto& bc : conditions_) {
    if (!bc.constrains_velocity()) continue;
    const IndexField set = node_sets_[bc.node_set].nodes;
    const double h0 = bc.components[0] ? 0.0 : 1.0, h1 = bc.components[1] ? 0.0 : 1.0,
                 h2 = bc.components[2] ? 0.0 : 1.0;  // 0 where held
    Kokkos::parallel_for(
        "pdimpact::held_components", NodeRange(0, static_cast<int>(set.extent(0))),
        KOKKOS_LAMBDA(int k) {
          const int i = set(k);
          free(i, 0) *= h0;
          free(i, 1) *= h1;
          free(i, 2) *= h2;
        });
  }
  return free;
}

double Simulation::kinetic_energy() const {
  const double added = inertia_ ? inertia_->added_kinetic_energy(v_) : 0.0;
  return comm::sum(added +
                   pdimpact::kinetic_energy(v_, properties_.density, nodes_.volume, nodes_.owned));
}

std::int64_t Simulation::broken_bonds() const {
  std::int64_t copies = 0;
  for (const auto& model : bond_models_) copies += model->broken_bond_copies();
  return comm::sum(copies) / 2;
}

void Simulation::compute_damage(const ScalarField& damage) const {
  const int n = nodes_.owned;
  const IndexField broken("pdimpact::broken_bond_count", n), stored("pdimpact::bond_count", n);
  for (const auto& model : bond_models_) model->count_bonds(broken, stored, n);
  Kokkos::parallel_for(
      "pdimpact::damage", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
        damage(i) =
            stored(i) > 0 ? static_cast<double>(broken(i)) / static_cast<double>(stored(i)) : 0.0;
      });
}

double Simulation::short_range_energy() const {
  return short_range_ ? comm::sum(short_range_->energy()) : 0.0;
}

double Simulation::stable_step(double node_spring, double extra_per_volume) const {
  // The first model's step, with the other models' stiffness per node added.
  const int n = nodes_.owned;
  ScalarField others;
  for (std::size_t k = 1; k < bond_models_.size(); ++k) {
    if (k == 1) {
      others = ScalarField("pdimpact::other_models_stiffness", n);
      bond_models_[k]->node_stiffness(nodes_.volume, others, n);
      continue;
    }
    const ScalarField more("pdimpact::more_stiffness", n);
    bond_models_[k]->node_stiffness(nodes_.volume, more, n);
    Kokkos::parallel_for(
        "pdimpact::add_stiffness", NodeRange(0, n), KOKKOS_LAMBDA(int i) { others(i) += more(i); });
  }
  return comm::min(bond_models_.front()->stable_time_step(properties_.density, nodes_.volume, n,
                                                          node_spring, extra_per_volume, others));
}

double Simulation::node_stiffness() const {
  double k = 0;
  for (const auto& model : bond_models_) {
    k = std::max(k, model->max_node_stiffness(nodes_.volume, nodes_.owned));
  }
  return comm::max(k);
}

double Simulation::strain_energy() const {
  const BondModelInput in = bond_model_input();
  double local = 0;
  for (const auto& model : bond_models_) local += model->strain_energy(in);
  return comm::sum(local);
}

std::array<double, 3> Simulation::linear_momentum() const {
  auto p = pdimpact::linear_momentum(v_, properties_.density, nodes_.volume, nodes_.owned);
  for (auto& c : p) c = comm::sum(c);
  return p;
}

std::size_t Simulation::node_bytes() const {
  std::size_t bytes = 0;
  for (const auto& v : {nodes_.x, u_, v_, y_, f_}) bytes += v.span() * sizeof(double);
  for (const auto& s : {nodes_.volume, properties_.density}) bytes += s.span() * sizeof(double);
  // A pure PMB deck's stiffness and critical stretch are its model's constants (counted there).
  if (lamina_) {
    bytes += (properties_.stiffness.span() + properties_.critical_stretch.span()) * sizeof(double);
  }
  bytes += (nodes_.material.span() + nodes_.region.span()) * sizeof(int);
  for (const auto& model : bond_models_) bytes += model->node_bytes();
  if (inertia_) bytes += inertia_->bytes() + a_.span() * sizeof(double);
  return bytes;
}

std::size_t Simulation::bond_bytes() const {
  std::size_t bytes = 0;
  for (const auto& model : bond_models_) bytes += model->bond_bytes();
  return bytes;
}

bool Simulation::closed_system() const {
  using Type = BoundaryCondition::Type;
  return std::none_of(conditions_.begin(), conditions_.end(), [](const BoundaryCondition& bc) {
    return bc.type == Type::PrescribedVelocity || bc.type == Type::BodyForce;
  });
}

std::vector<std::string> Simulation::history_columns() const {
  std::vector<std::string> c = {
      "step", "time_s", "kinetic_energy_J", "strain_energy_J", "total_energy_J", "broken_bonds"};
  if (short_range_) c.push_back("short_range_energy_J");
  if (viscous_) c.push_back("viscous_dissipation_J");
  if (lamina_) c.push_back("breakage_dissipation_J");
  if (impactor_) {
    for (const char* name :
         {"impactor_x_m", "impactor_y_m", "impactor_z_m", "impactor_vx_m_s", "impactor_vy_m_s",
          "impactor_vz_m_s", "contact_force_x_N", "contact_force_y_N", "contact_force_z_N",
          "contact_energy_J", "impactor_kinetic_energy_J"}) {
      c.push_back(name);
    }
  }
  for (const auto& bc : conditions_) {
    if (!bc.constrains_velocity()) continue;
    std::string name = bc.name;  // CSV-friendly: no spaces or commas
    std::replace_if(
        name.begin(), name.end(), [](char ch) { return ch == ' ' || ch == ','; }, '_');
    for (const char* axis : {"x", "y", "z"}) c.push_back("reaction_" + name + "_" + axis + "_N");
  }
  return c;
}

std::vector<double> Simulation::history_row() const {
  const double kinetic = kinetic_energy();
  const double strain = strain_energy();
  // Total energy counts the impactor's kinetic, the contact and the short-range energy too.
  const double impactor_energy =
      impactor_ ? impactor_->kinetic_energy() + impactor_->contact_energy : 0.0;
  const double overlap = short_range_energy();
  const double viscous = viscous_dissipation();
  const double breakage = breakage_dissipation();
  std::vector<double> row = {static_cast<double>(step_),
                             time_,
                             kinetic,
                             strain,
                             kinetic + strain + impactor_energy + overlap + viscous + breakage,
                             static_cast<double>(broken_bonds())};
  if (short_range_) row.push_back(overlap);
  if (viscous_) row.push_back(viscous);
  if (lamina_) row.push_back(breakage);
  if (impactor_) {
    const RigidImpactor& m = *impactor_;
    for (double value :
         {m.position[0], m.position[1], m.position[2], m.velocity[0], m.velocity[1], m.velocity[2],
          m.force[0], m.force[1], m.force[2], m.contact_energy, m.kinetic_energy()}) {
      row.push_back(value);
    }
  }
  for (const auto& bc : conditions_) {
    if (!bc.constrains_velocity()) continue;
    const auto& set = node_sets_[bc.node_set];
    auto r = reaction_force(set, nodes_.volume, f_);
    if (viscous_) {  // the supports also hold the rate term's force
      const auto extra = reaction_force(set, nodes_.volume, viscous_->mean_force());
      for (int d = 0; d < 3; ++d) r[d] += extra[d];
    }
    for (double c : r) row.push_back(comm::sum(c));
  }
  return row;
}

}  // namespace pdimpact
