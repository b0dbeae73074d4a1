#pragma once
// A simulation assembled from a validated deck: the model (nodes, bonds, materials, boundary
// conditions) and the explicit time loop with its output.
#include <array>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pdimpact/contact/impactor_path.hpp"
#include "pdimpact/contact/rigid_impactor.hpp"
#include "pdimpact/contact/short_range_forces.hpp"
#include "pdimpact/contact/shot_outcome.hpp"
#include "pdimpact/core/phase_timer.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/geometry/node_set.hpp"
#include "pdimpact/geometry/nodes.hpp"
#include "pdimpact/geometry/region.hpp"
#include "pdimpact/input/deck.hpp"
#include "pdimpact/material/lamina.hpp"
#include "pdimpact/material/lamina_model.hpp"
#include "pdimpact/material/laminate_definition.hpp"
#include "pdimpact/material/mixed_model.hpp"
#include "pdimpact/material/pmb.hpp"
#include "pdimpact/material/pmb_properties.hpp"
#include "pdimpact/output/field_writer.hpp"
#include "pdimpact/output/output_settings.hpp"
#include "pdimpact/parallel/partition.hpp"
#include "pdimpact/setup/memory_estimate.hpp"
#include "pdimpact/solver/bond_model.hpp"
#include "pdimpact/solver/boundary_conditions.hpp"
#include "pdimpact/solver/force_term.hpp"
#include "pdimpact/solver/interply_inertia.hpp"
#include "pdimpact/solver/pmb_bond_force.hpp"
#include "pdimpact/solver/viscous_step.hpp"

namespace pdimpact {

/// The column of Simulation::history_row with the total energy (after step, time, kinetic and
/// strain energy).
constexpr int kHistoryTotalEnergy = 4;

struct RunSummary {
  long steps = 0;
  double time = 0;
  double wall_seconds = 0;  // the whole run's, with the runs before a restart
  double kinetic_energy = 0;
  double strain_energy = 0;
  std::int64_t broken_bonds = 0;
  double max_damage = 0;
  // With an impactor:
  Outcome outcome = Outcome::Undecided;
  double impact_velocity = 0;    // along the flight axis [m/s]
  double residual_velocity = 0;  // along the flight axis; < 0 rebound [m/s]
  double absorbed_energy = 0;    // impactor kinetic energy lost [J]
  double peak_force = 0;         // [N]
  PerforationRule perforation_rule = PerforationRule::None;  // which rule decided a perforation
};

class Simulation {
 public:
  /// Builds the model; throws InputError for decks that validate but make no sense.
  explicit Simulation(const input::Deck& deck);
  // The bond models point into the simulation's model data.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// `pdimpact check`: derived values (counts, horizon, bond constants, time step, memory).
  void print_check(std::ostream& os) const;
  /// The stable step of the bonds alone, without the contact spring and short-range stiffness,
  /// for print_check (another estimate of the highest mode: a run does not need it).
  void find_step_without_contact();
  /// What the deck asks for that is accepted but may not be meant (an adjusted spacing, ...).
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Runs to the end, writing fields, histories and the summary; progress goes to `log`.
  RunSummary run(std::ostream& log);
  void set_output_directory(const std::string& directory) { output_.directory = directory; }

  /// Writes the state a run needs to go on (fields, broken bonds, impactor, time) to `path`.
  void write_checkpoint(const std::string& path) const;
  /// Continues from a checkpoint written by the same deck; the run then goes on from its step
  /// and gives the same results as one that never stopped. Its output also carries the
  /// checkpointed run's history rows and snapshots from before that step (from the
  /// checkpoint's directory), so that it records the whole run.
  void restore_checkpoint(const std::string& path);
  /// The directory of the checkpoint this run continues ("" for a fresh run).
  const std::string& continued_directory() const { return continued_directory_; }

  // Stepping, for tests and benchmarks. The constructor leaves the state at t = 0 with forces
  // evaluated.
  void step();
  long step_count() const { return step_; }
  long total_steps() const { return total_steps_; }
  double time() const { return time_; }
  double time_step() const { return dt_; }
  int contact_substeps() const { return contact_substeps_; }
  /// Whether no boundary condition does work (Fixed supports and initial velocities only, no
  /// prescribed velocity or body force): the total energy of history_row can then only fall
  /// (dissipation is in it), to the integration's error.
  bool closed_system() const;
  double stable_time_step() const { return stable_dt_; }
  double horizon() const { return horizon_; }
  double grid_spacing() const { return grid_spacing_; }

  // Totals over all ranks (collective under MPI).
  double kinetic_energy() const;
  double strain_energy() const;
  std::array<double, 3> linear_momentum() const;
  std::int64_t broken_bonds() const;
  BondKernelData bond_data() const;

  /// This rank's nodes (owned, then ghosts) and bonds; the whole model on one rank.
  const Nodes& nodes() const { return nodes_; }
  int global_node_count() const { return global_nodes_; }
  const Partition& partition() const { return partition_; }
  const BondList& bonds() const { return bonds_; }
  const NodeProperties& properties() const { return properties_; }
  const std::vector<PmbMaterial>& materials() const { return materials_; }
  const std::vector<NodeSet>& node_sets() const { return node_sets_; }
  const LaminaModel* lamina() const { return lamina_ ? &*lamina_ : nullptr; }
  const VectorField& displacement() const { return u_; }
  const VectorField& velocity() const { return v_; }
  const VectorField& force() const { return f_; }
  /// The rigid impactor, or nullptr when the deck has none.
  const RigidImpactor* impactor() const { return impactor_ ? &*impactor_ : nullptr; }
  /// The lamina rate term's split step, or nullptr without a rate term.
  const ViscousStep* viscous_step() const { return viscous_ ? &*viscous_ : nullptr; }
  /// The interply inertia (Solver/Interply Inertia > 0), else null.
  const InterplyInertia* interply_inertia() const { return inertia_ ? &*inertia_ : nullptr; }
  /// Energy the rate term has dissipated since t = 0 (0 without one) [J].
  double viscous_dissipation() const;
  /// What the lamina's bonds held when they broke and the cohesive law dissipated, all ranks [J]
  /// (collective; 0 without a lamina).
  double breakage_dissipation() const;
  /// Energy of short-range overlaps (0 when the deck has no Short-Range Forces) [J].
  double short_range_energy() const;
  const PhaseTimer& timers() const { return timers_; }
  PhaseTimer& timers() { return timers_; }
  /// The bond models in force order (the first writes the force, the others add theirs).
  const std::vector<std::unique_ptr<BondModel>>& bond_models() const { return bond_models_; }
  /// Per owned node the fraction of its bonds (all models') that are broken.
  void compute_damage(const ScalarField& damage) const;
  const OutputSettings& output() const { return output_; }
  /// The nodes as output writes them (all ranks' in global order, collective): positions,
  /// volumes, material ids (a mixed deck's laminae first, then its PMB materials), regions.
  output::MeshData output_mesh() const;
  /// The history's column names and this step's row (collective).
  std::vector<std::string> history_columns() const;
  std::vector<double> history_row() const;
  /// Bytes held by node and bond arrays.
  std::size_t node_bytes() const;
  std::size_t bond_bytes() const;

 private:
  /// A deck of plain lattices: builds only this rank's part of the nodes and bonds.
  void build_local_part();
  /// Node set `set`'s local rows, its ghosts included (a bond with an end in the set); the
  /// deck's Node Sets list `sets` gives its shape.
  IndexField set_with_ghosts(const input::Section& sets, int set) const;
  /// How far outside its shape a node still belongs to a node set (round-off) [m].
  double node_set_tolerance() const { return 1e-6 * grid_spacing_; }
  /// Cuts the model down to this rank's partition (a whole-model set-up) or completes the ghost
  /// properties (a local one); refuses more ranks than the model can use.
  void distribute();
  /// The bond models over this rank's bonds: the lamina model or the pure PMB one, then a mixed
  /// deck's PMB part.
  void assemble_bond_models();
  BondModelInput bond_model_input() const;
  /// The forces besides the bonds', in the order they are added: body forces, short-range
  /// forces, the impactor's contact.
  void assemble_force_terms();
  /// The bond models' forces into f_ from y_ (its ghosts current).
  void compute_bond_forces();
  void compute_forces();
  void apply_constraints(double time);
  /// Impactor velocity += h F / M.
  void kick_impactor(double h);
  /// With Contact Substeps > 1: the contact force densities into f_contact_ (and the
  /// impactor's force), and the kick v += h M^-1 f_contact_ (M*^-1 with the interply inertia).
  void compute_contact();
  void kick_contact(double h);
  /// The node fields a checkpoint holds: u, v, y, f and the contact's force in substeps.
  std::vector<VectorField> checkpoint_fields() const;
  /// One velocity Verlet step of all forces, or with the contact in substeps (Solver/Contact
  /// Substeps), each before the rate term's split step.
  void step_with_one_kick();
  void step_with_contact_substeps();
  /// The penalty spring's own stable step 2 sqrt(rho V / k), least over the nodes [s].
  double contact_spring_step() const;
  /// Silling-Askari stable step of the bond models with a contact spring and extra stiffness.
  double stable_step(double node_spring, double extra_per_volume) const;
  /// The highest squared angular frequency [1/s^2] of the bond models' forces linearised
  /// about the reference state, with every node free and on a spring to the ground of
  /// 2 (node_spring / V + extra_per_volume) per volume (a contact spring and further stiffness
  /// as Silling-Askari counts them), by power iteration (driver/stable_step_estimate.cpp);
  /// infinite where a density or modulus is too extreme to compute with. Leaves y_ = x, f_ = 0.
  double highest_mode_rate_squared(double node_spring, double extra_per_volume);
  /// The stable step: Highest Mode's or Silling-Askari's, with the interply inertia made for
  /// the step it gives (a few estimates, each with the mass made for the step before).
  void find_stable_step(const input::Section& solver, double contact_spring,
                        double short_range_stiffness);
  /// v += h M^-1 f, or h M*^-1 f with the interply inertia.
  void kick(double h);
  /// Largest spring stiffness of a node on its bonds [N/m] (default contact stiffness).
  double node_stiffness() const;
  /// 1 for each free velocity component of the owned nodes, 0 where a condition holds it.
  VectorField free_components() const;
  /// Hat Noodle regions: their spacing across is at most their nodes' nearest neighbour
  /// distance (the short-range contact distance scales with it).
  void fit_noodle_spacing();
  /// Surveys the impactor's path (impactor_path_) and refuses an impactor that overlaps the
  /// target at t = 0, whose path misses it, that cannot reach it within `longest_time` (End Time
  /// and any extension) or that would cross more than the smallest node spacing in a step.
  void check_impactor_path(const input::Section& impactor, double longest_time);
  /// A warning when the snapshots could need more than the free space under the output
  /// directory (an upper estimate), else empty.
  std::string output_size_warning() const;
  /// Leaves the bonds that cross a Bond Filter out of bonds_ (before any calibration); a filter
  /// that cuts none is an error.
  void apply_bond_filters(const input::Section& list);
  /// Moves the end of an undecided shot by a chunk, up to Maximum Extension; false when there
  /// is no extension left. Says so on `log` unless it is null.
  bool extend_undecided_shot(std::ostream* log);
  /// The impactor's speed, contact and distance to the exit plane, in words.
  std::string shot_state() const;
  /// Whether nothing in the target can brake the impactor any more (ShotTracker's path-clear
  /// rule; collective): the nodes' damage is counted only where a node ahead flies faster.
  bool impactor_path_clear() const;

  std::string file_;
  std::uint64_t physics_fingerprint_ = 0;  // input/deck_fingerprint.hpp, kept in checkpoints
  std::string deck_xml_;                   // the deck as run, written to the output
  std::string title_;
  std::vector<std::string> warnings_;  // printed by check and at the start of a run
  std::vector<std::pair<std::string, std::int64_t>> filter_cuts_;  // bonds each filter cut
  MemoryEstimate memory_estimate_;
  double memory_limit_ = 0;  // [bytes]; 0: unknown
  double grid_spacing_ = 0;
  double horizon_ = 0;
  std::vector<PmbMaterial> materials_;
  std::vector<LaminaMaterial> laminae_;
  std::vector<LaminateDefinition> laminates_;
  std::vector<Region> regions_;
  Nodes nodes_;
  BondList bonds_;
  Partition partition_;
  // Set up by build_local_part: nodes_ and bonds_ are this rank's part from the start.
  bool local_setup_ = false;
  int global_nodes_ = 0;
  std::int64_t global_stored_bonds_ = 0;
  NodeProperties properties_;
  std::vector<NodeSet> node_sets_;
  std::vector<BoundaryCondition> conditions_;
  OutputSettings output_;
  std::optional<RigidImpactor> impactor_;
  std::optional<ShotTracker> shot_;  // with an impactor
  double initial_impactor_energy_ = 0;
  ImpactorPath impactor_path_;  // at t = 0 (check_impactor_path's survey)
  std::optional<ShortRangeForces> short_range_;
  std::optional<LaminaModel> lamina_;  // laminate regions: the lamina bond model
  // A deck mixing PMB and laminate regions (material/mixed_model.hpp): its PMB bonds, which
  // bonds_ (the lamina's then) leaves out, and each local PMB bond's global row (checkpoints).
  std::optional<PmbPart> pmb_part_;
  std::vector<std::int64_t> pmb_bond_rows_;
  std::int64_t global_pmb_bonds_ = 0;
  std::optional<ViscousStep> viscous_;  // its rate term, where a lamina has Rate Time > 0
  // Solver/Interply Inertia > 0: the mass M + beta K_ip, and the accelerations M*^-1 f of the
  // current forces (a_current_ false where f_ changed since).
  std::optional<InterplyInertia> inertia_;
  VectorField a_;
  bool a_current_ = false;
  double inertia_made_for_ = 0;  // the step its mass is made for [s]
  int inertia_rounds_ = 0;       // the estimates with an added mass that found it
  // The bond models in force order (solver/bond_model.hpp), and for checkpoints each one's
  // dataset prefix, its local bonds' global rows (null: the partition's, made when needed) and
  // its global stored bond count.
  std::vector<std::unique_ptr<BondModel>> bond_models_;
  struct CheckpointRows {
    std::string prefix;
    const std::vector<std::int64_t>* rows = nullptr;
    std::int64_t global = 0;
  };
  std::vector<CheckpointRows> checkpoint_rows_;
  std::vector<std::unique_ptr<ForceTerm>> force_terms_;  // after the bond models, in order
  // Solver/Contact Substeps > 1: the contact term kept out of force_terms_, its force
  // densities and (with the interply inertia) its accelerations.
  int contact_substeps_ = 1;
  std::unique_ptr<ForceTerm> contact_term_;
  VectorField f_contact_, a_contact_;
  double contact_step_ = 0;  // contact_spring_step(), for `check`

  VectorField u_, v_, y_, f_;
  VectorField y_previous_;  // with a lamina: the positions before this step's drift
  double stable_dt_ = 0;
  double bond_stable_dt_ = 0;        // without the contact spring
  double silling_askari_dt_ = 0;     // Silling and Askari's bound, for `check`
  std::string stable_step_method_;   // Solver/Stable Step
  std::string continued_directory_;  // restore_checkpoint's
  // Wall time of the run before the restored checkpoint (its record; < 0: the checkpoint has
  // none) and this process's clock since its run began: a checkpoint stores their sum.
  double earlier_wall_seconds_ = 0;
  Kokkos::Timer run_timer_;
  double safety_factor_ = 0.8;
  double dt_ = 0;
  long total_steps_ = 0;
  long end_steps_ = 0;        // the steps to End Time (with an impactor)
  long extension_chunk_ = 0;  // steps added at a time to an undecided shot
  long max_steps_ = 0;        // End Time plus the Maximum Extension, in steps
  long step_ = 0;
  double time_ = 0;
  PhaseTimer timers_;
};

}  // namespace pdimpact
