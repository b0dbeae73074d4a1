#pragma once
// The lamina bond model's data, set up from laminate regions: the bond list restricted to the
// model's families (in-layer bonds; interply bonds between nodes of adjacent layers at the same
// place in the layers' planes, and across a skin-stringer bondline), each bond's family and
// micromodulus, and the per-node constants from the calibration of the node's layer (see
// lamina_calibration.hpp for the model). Layers are described in their own plane coordinates
// (Nodes::ply), so curved layers (hat stringers) use the flat model locally.
#include <functional>
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/geometry/nodes.hpp"
#include "pdimpact/geometry/region.hpp"
#include "pdimpact/material/lamina.hpp"
#include "pdimpact/material/lamina_calibration.hpp"
#include "pdimpact/material/pmb_properties.hpp"

namespace pdimpact {

enum BondFamily : std::uint8_t { kFiberBond = 1, kMatrixBond = 2, kInterplyBond = 3 };

struct LaminaModel {
  BondList bonds;  // the model's families only; each node's in-layer bonds first, then interply
  OffsetField interply_begin;  // per node: index of its first interply bond
  // Each node's in-layer neighbours (set_in_layer_groups): group k of node i, k in
  // [group_offsets(i), group_offsets(i + 1)), holds the stored bonds [group_bond(k),
  // min(group_bond(k + 1), interply_begin(i))), one or two, to one neighbour: a homogeneously
  // smeared layer stores a fibre and a matrix bond to each with the same reference data, and
  // the kernels measure the neighbour once. group_bond ends with the bond count.
  OffsetField group_offsets, group_bond;
  FlagField family;          // per bond: BondFamily
  ScalarField micromodulus;  // per bond: C_f, C_m(phi), or c_n (mean of the two ends)
  // Per bond failure limits: fibre e_ft0 / e_fc0; matrix e_mt0 / e_mc0 for bonds across the
  // fibre, +-e_ms0/2 for bonds at 45 degrees (they see half the engineering shear strain);
  // interply: the cohesive law's onset strain eps_n0 = N A / (c V_i V_j) and onset shear
  // |S gamma|_0 = S A / (V_i V_j) (material/interply_cohesive.hpp).
  ScalarField limit_tension, limit_compression;
  ScalarField interply_damage;   // per bond: the cohesive damage d of interply bonds (0 else)
  ScalarField dilatation;        // per node: k [Pa]
  ScalarField weighted_volume;   // per node: m = sum over in-layer bonds of |xi|^2 V [m^5]
  ScalarField shear13, shear23;  // per node: interply shear micromoduli along / across the fibre
  ScalarField fiber_cos, fiber_sin;  // per node: fibre direction in the x-y plane
  PlaneField ply;                    // per node: coordinates in the layer's plane (Nodes::ply)
  ScalarField softening;             // per node: eps_0 of the matrix softening
  ScalarField rate_time;             // per node: tau of the rate term D eps-dot = tau c eps-dot
  ScalarField mixed_mode_exponent;   // per node: eta of the Benzeggagh-Kenane rule
  // The zero-energy-mode control (solver/layer_fit.hpp): per node its modulus c_i [Pa m^-4]
  // (0: off, and for nodes without interply bonds, which have no frame), the fit's length h;
  // scratch: each node's fit a (5), its energy's derivative dE/dn along its layer normal [J]
  // and dE/dq by its frame's quality q (layer_frame::gate) [J].
  ScalarField hourglass;
  double fit_length = 1;
  bool has_hourglass = false;
  Kokkos::View<double* [5], Kokkos::LayoutRight, MemSpace> fit;
  Kokkos::View<double* [4], Kokkos::LayoutRight, MemSpace> fit_normal_gradient;
  // Cache of each node's fit matrix (layer_fit::factor): its factor L (15), tr(M), and 1 + the
  // number of intact in-layer bonds it was made from (0: none yet). Bonds only break, so a
  // changed count is a changed set, and the factor is remade then.
  Kokkos::View<double* [17], Kokkos::LayoutRight, MemSpace> fit_factor;
  // The reference state: per node its fit a_0 (the regularisation's centre), per bond
  // (in-layer ones used) the residual of this copy and of the other copy (j -> i), subtracted
  // so that a curved reference layer stores nothing.
  Kokkos::View<double* [5], Kokkos::LayoutRight, MemSpace> reference_fit;
  PlaneField fit_reference;
  bool has_rate = false;            // some node has tau > 0
  bool has_interply = false;        // some layers are bonded (frames and frame forces)
  std::int64_t bondline_bonds = 0;  // interply bonds across skin-stringer bondlines
  // Under MPI the arrays hold this rank's partition (parallel/partition.hpp): `owned` nodes,
  // then ghosts without bonds. Pairs are ordered by global id, which does not depend on it.
  int owned = 0;
  IndexField global_id;
  // Interply pairs, each computed once per rank (by its lower node, or by the owned end where
  // the other is a ghost, always oriented from the lower global id): per node the first slot of
  // its interply bonds (bond b's slot is interply_slot(i) + b - interply_begin(i)), per slot
  // the pair, and per pair the reference bond vector's (u, w, n') components in its pair frame
  // (layer_frame.hpp; from the lower node, so that the reference state has no shear however the
  // layers curve, and n' gives the crack faces' reference gap), its toughness G_Ic A and G_IIc A
  // [J], the pass 2a results (force per V_i V_j, frame derivatives, damage, the shear energy
  // before the frames' gates [J]) and a broken flag.
  OffsetField interply_slot;
  IndexField interply_pair;
  VectorField interply_reference;
  PlaneField interply_toughness;
  Kokkos::View<double* [11], Kokkos::LayoutRight, MemSpace> pair_result;
  FlagField pair_broken;
  FlagField pair_bondline;  // per pair: 1 where it bonds two regions (a skin-stringer bondline)
  // The interply pairs' effective strengths (after the cohesive law's limits), for `check` [Pa].
  double normal_strength_min = 0, normal_strength_max = 0;
  double shear_strength_min = 0, shear_strength_max = 0;
  // Per node, cumulative [J]: the strain energy its in-layer bonds held when they broke (with
  // the change of its dilatation energy, of its control energy and of its pairs' shear energy
  // as its frame turns), and the cohesive law's dissipation of the interply pairs it computes
  // (lamina_forces.hpp), so that the energy balance closes. A restart
  // carries the earlier total in breakage_energy_before (on rank 0).
  ScalarField breakage_energy;
  double breakage_energy_before = 0;
  ScalarField theta;            // scratch: in-layer dilatation
  ScalarField dilatation_term;  // scratch: 2 k theta / m, the dilatation's bond force scale
  // Scratch: each node's layer frame record (solver/layer_frame.hpp, with its state, its gate
  // and the gate's slope) and frame stress Q / V = dE/dF K^-1 / V (3 x 2, row-major) for the frame
  // forces.
  Kokkos::View<double* [20], Kokkos::LayoutRight, MemSpace> layer;
  Kokkos::View<double* [6], Kokkos::LayoutRight, MemSpace> frame_stress;
  // Scratch: each node's t, n, frame state and gate before this step's breaks changed them
  // (the count of what the breaks released, lamina_forces.hpp).
  Kokkos::View<double* [8], Kokkos::LayoutRight, MemSpace> frame_before;

  struct LayerReport {
    std::string region;
    int layer;
    double fiber_angle_deg;  // in the layer's plane coordinates
    lamina_model::Calibration calibration;
  };
  std::vector<LayerReport> calibrations;  // one per distinct layer geometry, for `check`
};

/// Where an array of the model has its rows: one per node (owned, then ghosts), one per stored
/// bond (the model's bond list's order), or one per interply pair.
enum class ArrayRows { Node, Bond, Pair };
/// What an array holds: set-up constants, state a run carries from step to step (checkpoints
/// hold it), a running per-node tally whose total checkpoints hold (breakage_energy_before), or
/// scratch that each step recomputes.
enum class ArrayRole { Constant, State, Tally, Scratch };

/// Calls f(name, view, rows, role) for every per-node, per-bond and per-pair array of the model
/// (LaminaModel or const LaminaModel), except its bond list (a BondList of its own) and the
/// index arrays that locate the interply bonds' pairs (interply_begin, interply_slot,
/// interply_pair: cutting the model to a rank renumbers them) and the in-layer groups
/// (group_offsets, group_bond: set_in_layer_groups remakes them). This is the one list of the
/// arrays: distribution to ranks (parallel/local_model.hpp), checkpoints and the byte counts
/// follow from it, so a new array is declared here and nowhere else.
template <class Model, class F>
void for_each_array(Model& m, F&& f) {
  using R = ArrayRows;
  using A = ArrayRole;
  f("family", m.family, R::Bond, A::Constant);
  f("micromodulus", m.micromodulus, R::Bond, A::Constant);
  f("limit_tension", m.limit_tension, R::Bond, A::Constant);
  f("limit_compression", m.limit_compression, R::Bond, A::Constant);
  f("interply_damage", m.interply_damage, R::Bond, A::State);
  f("fit_reference", m.fit_reference, R::Bond, A::Constant);
  f("dilatation", m.dilatation, R::Node, A::Constant);
  f("weighted_volume", m.weighted_volume, R::Node, A::Constant);
  f("shear13", m.shear13, R::Node, A::Constant);
  f("shear23", m.shear23, R::Node, A::Constant);
  f("fiber_cos", m.fiber_cos, R::Node, A::Constant);
  f("fiber_sin", m.fiber_sin, R::Node, A::Constant);
  f("ply", m.ply, R::Node, A::Constant);
  f("softening", m.softening, R::Node, A::Constant);
  f("rate_time", m.rate_time, R::Node, A::Constant);
  f("mixed_mode_exponent", m.mixed_mode_exponent, R::Node, A::Constant);
  f("hourglass", m.hourglass, R::Node, A::Constant);
  f("reference_fit", m.reference_fit, R::Node, A::Constant);
  f("fit", m.fit, R::Node, A::Scratch);
  f("fit_normal_gradient", m.fit_normal_gradient, R::Node, A::Scratch);
  f("fit_factor", m.fit_factor, R::Node, A::Scratch);
  f("breakage_energy", m.breakage_energy, R::Node, A::Tally);
  f("theta", m.theta, R::Node, A::Scratch);
  f("dilatation_term", m.dilatation_term, R::Node, A::Scratch);
  f("layer", m.layer, R::Node, A::Scratch);
  f("frame_stress", m.frame_stress, R::Node, A::Scratch);
  f("frame_before", m.frame_before, R::Node, A::Scratch);
  f("interply_reference", m.interply_reference, R::Pair, A::Constant);
  f("interply_toughness", m.interply_toughness, R::Pair, A::Constant);
  f("pair_result", m.pair_result, R::Pair, A::Scratch);
  f("pair_broken", m.pair_broken, R::Pair, A::Scratch);
  f("pair_bondline", m.pair_bondline, R::Pair, A::Constant);
}

/// Groups the in-layer bonds of each node by neighbour (LaminaModel::group_offsets): adjacent
/// bonds to one neighbour, two at most a group. For a model built or cut to a rank.
void set_in_layer_groups(LaminaModel& model);
/// Per-node density, a stiffness scale (the matrix micromodulus, for short-range forces) and no
/// PMB critical stretch, for the solver parts shared with PMB (0 density and stiffness at the
/// nodes of PMB regions: merge_pmb_properties fills them).
NodeProperties lamina_properties(const Nodes& nodes, const LaminaModel& model,
                                 const std::vector<LaminaMaterial>& laminae,
                                 const std::vector<Region>& regions);

/// Bonds with an end among `nodes` never break (their failure limits become infinite).
void disable_failure(LaminaModel& model, const IndexField& nodes, int count);
/// Interply bonds with both ends among `nodes` are broken (fully damaged). Returns how many
/// stored bonds (both copies of each) it broke.
std::int64_t delaminate(LaminaModel& model, const IndexField& nodes, int count);

/// What building one rank's part of the model needs from the others (the driver supplies it
/// from parallel/; without it the nodes are the whole model): element-wise maxima over all
/// ranks, in place, and the owners' values in a per-node field's ghost rows.
struct PartExchange {
  std::function<void(std::vector<double>&)> max = [](std::vector<double>&) {};
  std::function<void(const ScalarField&)> ghosts = [](const ScalarField&) {};
};

/// Builds the model for the laminate regions (and the bondlines between a hat stringer's
/// innermost layer and the top layer of a laminate plate right under its flanges). Throws
/// InputError (naming the region) when a layer cannot be calibrated. The interply pairs'
/// reference frames are left to solver/lamina_forces.hpp's set_interply_reference, which the
/// caller runs next. For a rank's part (nodes.owned < nodes.count, `full` holding the owned
/// nodes' bonds only, no hat stringer), `exchange` completes what needs other ranks: the
/// layers' interior family moments, the interply strength range, the ghosts' moments.
LaminaModel build_lamina_model(const Nodes& nodes, const BondList& full,
                               const std::vector<Region>& regions,
                               const std::vector<LaminaMaterial>& laminae, double horizon,
                               const std::string& file, const PartExchange& exchange = {});

}  // namespace pdimpact
