#pragma once
// What the time loop asks of a bond model (PMB: solver/pmb_model.hpp; the lamina model:
// solver/lamina_bond_model.hpp). A deck's bonds are split between one or more bond models over
// disjoint bond lists (a mixed deck: the lamina model's, then the PMB bonds with a PMB end); the
// first model writes the force, the others add theirs. Host-side interface: each call runs the
// model's own Kokkos kernels over this rank's owned nodes. The model's per-node, per-bond and
// per-pair arrays are declared with its data (e.g. for_each_array in material/lamina_model.hpp),
// which distribution to ranks and the byte counts follow.
#include <cstdint>
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/parallel/halo.hpp"

namespace pdimpact {

/// The fields a bond model reads, this rank's (owned nodes, then ghosts).
struct BondModelInput {
  VectorField x;           // reference positions
  VectorField y;           // current positions, current on the ghosts
  VectorField y_previous;  // positions before this step's drift (empty: not kept)
  ScalarField volume;
  int owned = 0;
  const Halo* halo = nullptr;
};

/// A per-node field a model adds to the damage output (its damage by bond family).
struct NamedNodeField {
  std::string name;
  ScalarField values;
};

/// A per-bond array (in the model's bond list's order) that a checkpoint carries besides the
/// broken flags, under its dataset name.
struct BondState {
  std::string name;
  ScalarField values;
};

class BondModel {
 public:
  virtual ~BondModel() = default;
  virtual const BondList& bonds() const = 0;

  /// Sets (`add` false) or adds to (`add` true) the owned nodes' force densities [N/m^3], and
  /// breaks the bonds the model's failure rule breaks.
  virtual void compute_forces(const BondModelInput& in, const VectorField& force, bool add) = 0;
  /// This rank's strain energy (owned nodes) [J]; call after compute_forces.
  virtual double strain_energy(const BondModelInput& in) const = 0;

  /// Silling-Askari stable step of the owned nodes on this model's bonds [s], before the safety
  /// factor, with a contact spring `node_spring` [N/m] at every node, further stiffness per
  /// volume `extra_per_volume` [N/m^4] and, if not empty, `extra_per_node` [N/m^4] (the other
  /// models' node_stiffness).
  virtual double stable_time_step(const ScalarField& density, const ScalarField& volume, int count,
                                  double node_spring, double extra_per_volume,
                                  const ScalarField& extra_per_node) const = 0;
  /// Each owned node's stiffness per volume on its intact bonds [N/m^4]: its share of another
  /// model's stable step.
  virtual void node_stiffness(const ScalarField& volume, const ScalarField& stiffness,
                              int count) const = 0;
  /// max_i V_i sum_j V_j c_ij / |xi_ij| over the owned nodes [N/m] (default contact stiffness).
  virtual double max_node_stiffness(const ScalarField& volume, int count) const = 0;

  /// Broken stored bond copies on this rank (twice the physical bonds over all ranks).
  std::int64_t broken_bond_copies() const;
  /// Adds each owned node's broken and stored bond counts (the damage field is their ratio over
  /// all models).
  void count_bonds(const IndexField& broken, const IndexField& stored, int count) const;
  /// The model's damage by bond family (none for PMB), computed for the owned nodes.
  virtual std::vector<NamedNodeField> family_damage(int /*count*/) const { return {}; }

  /// Per-bond arrays beyond the broken flags that a restart needs.
  virtual std::vector<BondState> checkpoint_state() const { return {}; }
  /// Bytes of the model's per-node and per-bond arrays, its bond list included.
  virtual std::size_t node_bytes() const = 0;
  virtual std::size_t bond_bytes() const = 0;
};

}  // namespace pdimpact
