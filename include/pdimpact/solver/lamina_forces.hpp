#pragma once
// The lamina bond model's kernels (model in material/lamina_calibration.hpp), three passes:
//   1, per node: in-layer dilatation theta_i and the layer frame record (solver/layer_frame.hpp):
//      t_i = F e_x / |F e_x| and n_i = F e_x x F e_y / |F e_x x F e_y|, F the gradient of the
//      node's in-layer bonds ((sum Y (x) p w)(sum p (x) p w)^-1, p = the bond in the layer's
//      plane coordinates: x-y for plates, x and arc length for hat stringers; w = V_j for
//      intact bonds, 1e-6 V_j for broken ones, so that the frame is defined in any damage
//      state) and the frame's gate phi_i by its quality (1 unless the layer is folded towards
//      flat at the node; it weights the interply shear and the control that the frame carries);
//   2, per interply pair (computed once by its lower node, then gathered by both ends; under MPI
//      a pair with a ghost end is computed by the owned end, oriented from the lower global id):
//      c_n eps e V_j  +  phi_i phi_j R_ij S gamma V_j, gamma the tangential stretch
//      of the bond in the pair frame R_ij = [u, n x u, n] from the mean of both nodes' t and n
//      (the same at both ends: equal and opposite forces; objective: it turns with a rigid
//      rotation), S = (S_i + S_j) / 2 the shear micromoduli along / across each node's fibre;
//      to first order gamma is the engineering shear strain du_t/dz + du_z/dt, and plate bending
//      makes none. A broken pair keeps its crack faces apart: a compression-only penalty on
//      the gap along the pair frame's normal (crack_face_energy in lamina_forces.cpp), so that
//      faces that slide past each other still meet, whatever the in-plane spacing. Also the
//      node's frame stress Q = dE/dF K^-1 of the shear and crack-face energies;
//   3, per node, in-layer bonds: [c eps + 2 |xi| (k_i theta_i / m_i + k_j theta_j / m_j)] e V_j,
//      with the matrix micromodulus softened to c / (1 + eps / eps_0) in tension, plus the frame
//      forces (Q_i / V_i + Q_j / V_j) p w, so that the force is the exact energy gradient;
//   4, per node where pass 3 broke in-layer bonds: they leave the node's frame and fit, whose
//      change alters its control energy and its pairs' shear energy at fixed positions; that
//      drop joins the breakage energy (without it a panel's balance drifted by 3-4 % of the
//      impact energy: flat panel, README "Results").
// Passes 1 and 3 visit each in-layer neighbour once (a homogeneously smeared layer stores two
// bonds to each: LaminaModel::group_offsets), pass 1 with the fit's sums (pass 1b), pass 3 with
// the control's forces (pass 3b). Every pass sums each node's own bonds in list order:
// thread-count independent.
#include "pdimpact/core/types.hpp"
#include "pdimpact/material/lamina_model.hpp"
#include "pdimpact/parallel/halo.hpp"

namespace pdimpact {

/// Overwrites `force` with the elastic bond force densities (the rate term is a step of its
/// own: solver/viscous_step.hpp). `count` owned nodes; under MPI y must be current on the
/// ghosts, and `halo` carries the passes' results to them. `previous`, the previous step's
/// positions (ghosts included), makes the count of what broken bonds dissipated the one velocity
/// Verlet's balance needs (model.breakage_energy); without it they count at this step's strain.
void compute_lamina_forces(const LaminaModel& model, const VectorField& x, const VectorField& y,
                           const ScalarField& volume, const VectorField& force, int count,
                           const Halo& halo = Halo(), const VectorField& previous = VectorField());
/// Fills model.interply_reference: each interply bond's reference vector in its reference pair
/// frame, u, w and n' components; and model.fit_reference: each in-layer bond's residual of the
/// zero-energy-mode control in the reference state (layer_fit.hpp; zero on flat layers), for
/// both copies (called once after build_lamina_model). `count`: the owned nodes; for a rank's
/// part built alone, `halo` brings the ghosts' frames and the partner copies' residuals
/// (collective).
void set_interply_reference(LaminaModel& model, const VectorField& x, const ScalarField& volume,
                            int count, const Halo& halo = Halo());

/// Strain energy density of each node [J/m^3] (pass 1 must be current: call after forces).
void compute_lamina_energy_density(const LaminaModel& model, const VectorField& x,
                                   const VectorField& y, const ScalarField& volume,
                                   const ScalarField& energy, int count, const Halo& halo = Halo());
/// This rank's part of the strain energy (owned nodes) [J].
double lamina_strain_energy(const LaminaModel& model, const VectorField& x, const VectorField& y,
                            const ScalarField& volume, int count, const Halo& halo = Halo());
/// Silling-Askari step with each bond's own stiffness and a bound for the dilatation term [s].
/// The rate term does not enter: its split step is unconditionally stable. `extra_per_node`
/// (if not empty): further stiffness per volume of each node [N/m^4] (a mixed deck's PMB bonds).
double lamina_stable_time_step(const LaminaModel& model, const ScalarField& density,
                               const ScalarField& volume, int count, double node_spring,
                               double extra_per_volume,
                               const ScalarField& extra_per_node = ScalarField());
/// Each node's stiffness per volume on its bonds as the stable step counts it [N/m^4].
void compute_lamina_node_stiffness(const LaminaModel& model, const ScalarField& volume,
                                   const ScalarField& stiffness, int count);
/// max_i V_i sum_j V_j c_ij / |xi_ij| [N/m], the scale of the default contact stiffness.
double lamina_max_node_stiffness(const LaminaModel& model, const ScalarField& volume, int count);

}  // namespace pdimpact
