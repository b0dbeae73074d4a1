#include "pdimpact/solver/lamina_forces.hpp"

#include <algorithm>
#include <limits>

#include "pdimpact/core/math.hpp"
#include "pdimpact/material/interply_cohesive.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/solver/layer_fit.hpp"
#include "pdimpact/solver/layer_frame.hpp"

namespace pdimpact {
namespace {

/// Slots of LaminaModel::pair_result after pass 2a (after force and frame derivatives): the
/// pair's damage, and its shear energy (gated; 0 for a broken pair) for the gates' derivatives.
constexpr int kPairDamage = 9, kPairShearEnergy = 10;
/// The broken flag of an in-layer bond pass 3 has just broken, until account_breakage counts it.
constexpr Flag kBreaking = 2;
/// Slots of LaminaModel::fit_factor after the factor: tr(M) and the key (1 + intact bonds).
constexpr int kFitTrace = layer_fit::kMoments, kFitCount = layer_fit::kMoments + 1;
static_assert(kFitCount + 1 == 17, "LaminaModel::fit_factor's width");

/// Everything a lamina kernel reads, captured by value.
struct LaminaView {
  LaminaModel m;
  VectorField x, y;
  ScalarField volume;
  VectorField previous;  // the previous step's positions (empty: the breakage count uses y)

  KOKKOS_INLINE_FUNCTION bool interply(std::int64_t b) const {
    return m.family(b) == kInterplyBond;
  }
  /// Pairs are oriented by global id, so that every rank computes a pair the same way.
  KOKKOS_INLINE_FUNCTION bool lower(int i, int j) const { return m.global_id(i) < m.global_id(j); }
  /// The pair of node i's interply bond b.
  KOKKOS_INLINE_FUNCTION int pair_of(int i, std::int64_t b) const {
    return m.interply_pair(m.interply_slot(i) + (b - m.interply_begin(i)));
  }

  /// A bond's weight in its node's layer frame: intact bonds V_j, broken ones
  /// layer_frame::kBrokenBondWeight V_j (see layer_frame.hpp).
  KOKKOS_FORCEINLINE_FUNCTION static double frame_weight(Flag broken, double v) {
    return broken ? layer_frame::kBrokenBondWeight * v : v;
  }
  /// The gate of node i's frame (layer_frame::gate, set by pass 1) and its slope dphi/dq.
  KOKKOS_INLINE_FUNCTION double frame_gate(int i, double& slope) const {
    slope = m.layer(i, layer_frame::kGateSlope);
    return m.layer(i, layer_frame::kGate);
  }
  /// The gate now, or with `before` as it was before this step's breaks.
  KOKKOS_INLINE_FUNCTION double frame_gate(int i, bool before = false) const {
    double slope;
    return before ? m.frame_before(i, 7) : frame_gate(i, slope);
  }
  /// The zero-energy-mode control's modulus of node i, gated by its frame.
  KOKKOS_INLINE_FUNCTION double control_modulus(int i) const {
    return m.hourglass(i) > 0 ? frame_gate(i) * m.hourglass(i) : 0.0;
  }

  /// Group k of node i's in-layer neighbours (LaminaModel::group_offsets): its first stored
  /// bond and the last (the same where the group holds one), and the weight of the last one
  /// (0 where it is the first).
  struct Group {
    std::int64_t first, last;
    double second;
  };
  KOKKOS_FORCEINLINE_FUNCTION static Group group(const std::int64_t* __restrict group_bond,
                                                 std::int64_t k, std::int64_t mid) {
    const std::int64_t first = group_bond[k], next = group_bond[k + 1];
    const std::int64_t last = (next < mid ? next : mid) - 1;
    return Group{first, last, last > first ? 1.0 : 0.0};
  }
  /// How many of group g's bonds are intact (broken: 0 before this step's breaks; in pass 4,
  /// after them).
  KOKKOS_FORCEINLINE_FUNCTION static double intact_bonds(const Group& g, Flag first, Flag last) {
    return (first == 0 ? 1.0 : 0.0) + g.second * (last == 0 ? 1.0 : 0.0);
  }

  /// The zero-energy-mode control's sums over node i's intact in-layer neighbours, weights
  /// w = (intact bonds) V_j / |xi|, from which its fit follows once pass 1 has its normal n:
  /// with z = n . Y - z0 (z0 = fit_reference(b, 0)), sum w P z = n . PY - Pz0 and sum w z Y =
  /// YY n - z0Y, so one pass over the bonds serves the frame and the fit.
  struct FitSums {
    double PY[layer_fit::kTerms][3] = {};  // sum w P_k Y
    double Pz0[layer_fit::kTerms] = {};    // sum w P_k z0
    double YY[6] = {};                     // sum w Y Y^T: xx, xy, xz, yy, yz, zz
    double z0Y[3] = {};                    // sum w z0 Y
    double intact = 1;                     // 1 + the intact bonds: the fit factor's key
  };

  /// Pass 1 for node i: theta_i, the dilatation's force scale 2 k_i theta_i / m_i, and where
  /// the node has interply bonds its layer frame from the in-layer gradient F = (sum Y (x) p w)(sum
  /// p (x) p w)^-1, p the bond in the layer's plane coordinates, w its frame weight, and the
  /// frame's state (layer_frame.hpp); where its control is on (pass 1b) its fit. Each neighbour
  /// once, weighted by its intact (and broken) bonds.
  KOKKOS_INLINE_FUNCTION void kinematics(int i) const {
    if (m.has_hourglass && m.hourglass(i) > 0) {
      kinematics<true>(i);
    } else {
      kinematics<false>(i);
      if (m.has_hourglass) {
        for (int d = 0; d < 4; ++d) m.fit_normal_gradient(i, d) = 0;
      }
    }
  }
  template <bool with_fit>
  KOKKOS_INLINE_FUNCTION void kinematics(int i) const {
    const double* __restrict yp = y.data();
    const double* __restrict pp = m.ply.data();
    const double* __restrict vol = volume.data();
    const double* __restrict inv_length = m.bonds.inv_length.data();
    const int* __restrict neighbors = m.bonds.neighbors.data();
    const Flag* __restrict broken = m.bonds.broken.data();
    const std::int64_t mid = m.interply_begin(i), end = m.bonds.offsets(i + 1);
    const double pi0 = pp[2 * i], pi1 = pp[2 * i + 1];
    const double yi0 = yp[3 * i], yi1 = yp[3 * i + 1], yi2 = yp[3 * i + 2];
    const double inv_h = 1.0 / m.fit_length;
    double dil = 0, kxx = 0, kxy = 0, kyy = 0;
    double nx0 = 0, nx1 = 0, nx2 = 0, ny0 = 0, ny1 = 0, ny2 = 0;
    bool intact = true;
    FitSums fit;
    const std::int64_t* __restrict group_bond = m.group_bond.data();
    const double* __restrict reference = with_fit ? m.fit_reference.data() : nullptr;
    const std::int64_t first_group = m.group_offsets(i), end_group = m.group_offsets(i + 1);
    for (auto k = first_group; k < end_group; ++k) {
      const Group g = group(group_bond, k, mid);
      const std::size_t j = neighbors[g.first];
      const double e0 = yp[3 * j] - yi0, e1 = yp[3 * j + 1] - yi1, e2 = yp[3 * j + 2] - yi2;
      const double r = sqrt_(e0 * e0 + e1 * e1 + e2 * e2);
      const double il = inv_length[g.first], length = 1.0 / il;
      const double whole = intact_bonds(g, broken[g.first], broken[g.last]);
      const double w = whole * vol[j];
      const double wf =
          (whole + layer_frame::kBrokenBondWeight * (1.0 + g.second - whole)) * vol[j];
      dil += length * (r - length) * w;
      const double p0 = pp[2 * j] - pi0, p1 = pp[2 * j + 1] - pi1;
      kxx += p0 * p0 * wf;
      kxy += p0 * p1 * wf;
      kyy += p1 * p1 * wf;
      nx0 += e0 * p0 * wf;
      nx1 += e1 * p0 * wf;
      nx2 += e2 * p0 * wf;
      ny0 += e0 * p1 * wf;
      ny1 += e1 * p1 * wf;
      ny2 += e2 * p1 * wf;
      intact &= whole == 1.0 + g.second;
      if (with_fit) {
        double P[layer_fit::kTerms];
        layer_fit::basis(p0, p1, inv_h, P);
        const double wz = w * il, z0 = reference[2 * g.first], Y[3] = {e0, e1, e2};
        for (int q = 0; q < layer_fit::kTerms; ++q) {
          for (int d = 0; d < 3; ++d) fit.PY[q][d] += wz * P[q] * Y[d];
          fit.Pz0[q] += wz * P[q] * z0;
        }
        fit.YY[0] += wz * e0 * e0;
        fit.YY[1] += wz * e0 * e1;
        fit.YY[2] += wz * e0 * e2;
        fit.YY[3] += wz * e1 * e1;
        fit.YY[4] += wz * e1 * e2;
        fit.YY[5] += wz * e2 * e2;
        for (int d = 0; d < 3; ++d) fit.z0Y[d] += wz * z0 * Y[d];
        fit.intact += whole;
      }
    }
    const double mi = m.weighted_volume(i);
    const double theta = mi > 0 ? 2.0 * dil / mi : 0.0;
    m.theta(i) = theta;
    m.dilatation_term(i) = mi > 0 ? 2.0 * m.dilatation(i) * theta / mi : 0.0;
    if (mid == end) {  // no interply bonds: the frame is never read (nor the control on)
      m.layer(i, layer_frame::kGate) = 1;
      m.layer(i, layer_frame::kGateSlope) = 0;
      return;
    }

    const double nx[3] = {nx0, nx1, nx2}, ny[3] = {ny0, ny1, ny2};
    double rec[layer_frame::kSlots];
    const bool defined = layer_frame::node_frame(kxx, kxy, kyy, nx, ny, rec);
    for (int q = 0; q < layer_frame::kSlots; ++q) m.layer(i, q) = rec[q];
    const bool folded = !defined && layer_frame::spans(kxx, kxy, kyy);
    m.layer(i, layer_frame::kFaces) =
        folded ? layer_frame::kFolded
               : (intact ? layer_frame::kHoldsFaces : layer_frame::kHoldsFrame);
    // The gate: 0 folded flat, 1 for a strip's constant frame (whose derivatives vanish).
    double slope = 0;
    m.layer(i, layer_frame::kGate) =
        folded ? 0.0 : (defined ? layer_frame::gate(layer_frame::quality(rec), slope) : 1.0);
    m.layer(i, layer_frame::kGateSlope) = slope;
    if (with_fit) quadratic_fit(i, fit);
  }

  /// The basis P(p) of node i's in-layer bond to j (layer_fit.hpp), and its deformed vector Y.
  KOKKOS_INLINE_FUNCTION void fit_terms(int i, int j, double P[layer_fit::kTerms],
                                        double Y[3]) const {
    layer_fit::basis(m.ply(j, 0) - m.ply(i, 0), m.ply(j, 1) - m.ply(i, 1), 1.0 / m.fit_length, P);
    for (int d = 0; d < 3; ++d) Y[d] = y(j, d) - y(i, d);
  }
  KOKKOS_INLINE_FUNCTION void layer_normal(int i, double n[3]) const {
    for (int d = 0; d < 3; ++d) n[d] = m.layer(i, layer_frame::kN + d);
  }
  /// One past the last of node i's in-layer bonds from b on to b's neighbour. A mixed layer
  /// stores a fibre and a matrix bond to each neighbour, next to each other, with the same
  /// reference data: the control's passes visit the neighbour once, weighted by how many of
  /// them count (w = V_j / |xi| each).
  KOKKOS_INLINE_FUNCTION std::int64_t neighbour_end(int i, std::int64_t b) const {
    const auto end = m.interply_begin(i);
    const int j = m.bonds.neighbors(b);
    auto next = b + 1;
    while (next < end && m.bonds.neighbors(next) == j) ++next;
    return next;
  }
  /// How many of one neighbour's bonds [b, next) the control counts: the intact ones, and where
  /// `with_breaking` also those pass 3 has just broken (kBreaking), which were in this step's fit.
  KOKKOS_INLINE_FUNCTION double counting_bonds(std::int64_t b, std::int64_t next,
                                               bool with_breaking) const {
    double count = 0;
    for (auto c = b; c < next; ++c) {
      const Flag state = m.bonds.broken(c);
      count += state == 0 || (with_breaking && state == kBreaking);
    }
    return count;
  }
  /// The fitted datum of bond b: its transverse component n . Y less the reference state's
  /// residual (zero on flat layers), so that a curved reference layer fits exactly.
  KOKKOS_INLINE_FUNCTION double transverse(std::int64_t b, const double n[3],
                                           const double Y[3]) const {
    return layer_frame::dot3(n, Y) - m.fit_reference(b, 0);
  }

  /// Pass 1b for node i (zero-energy-mode control, after its frame, from pass 1's sums): the
  /// quadratic fit a of the transverse components n_i . Y - z0 of its intact in-layer bonds,
  /// weights V_j / |xi| (layer_fit.hpp), into m.fit, and its energy's dE/dn_i = V_i c_i sum w r
  /// Y into m.fit_normal_gradient (sum w r Y = sum w z Y - sum_k a_k sum w P_k Y). Broken means
  /// broken before this step, as for the frames: pass 3 breaks bonds after the fit. The
  /// moments' factor is kept (fit_factor) while the intact set is.
  KOKKOS_INLINE_FUNCTION void quadratic_fit(int i, const FitSums& sums) const {
    double slope;
    const double gate = frame_gate(i, slope);
    if (!(gate > 0)) {  // its frame folded: no control, no derivatives
      for (int d = 0; d < 4; ++d) m.fit_normal_gradient(i, d) = 0;
      return;
    }
    double* cache = &m.fit_factor(i, 0);
    if (cache[kFitCount] != sums.intact) {
      double M[layer_fit::kMoments] = {};
      fit_moments(i, M);
      cache[kFitTrace] = layer_fit::factor(M);
      for (int k = 0; k < layer_fit::kMoments; ++k) cache[k] = M[k];
      cache[kFitCount] = sums.intact;
    }
    double n[3], q[layer_fit::kTerms], a[layer_fit::kTerms];
    layer_normal(i, n);
    for (int k = 0; k < layer_fit::kTerms; ++k)
      q[k] = layer_frame::dot3(n, sums.PY[k]) - sums.Pz0[k];
    layer_fit::solve(cache, cache[kFitTrace], q, &m.reference_fit(i, 0), a);
    const double zY[3] = {sums.YY[0] * n[0] + sums.YY[1] * n[1] + sums.YY[2] * n[2] - sums.z0Y[0],
                          sums.YY[1] * n[0] + sums.YY[3] * n[1] + sums.YY[4] * n[2] - sums.z0Y[1],
                          sums.YY[2] * n[0] + sums.YY[4] * n[1] + sums.YY[5] * n[2] - sums.z0Y[2]};
    const double scale = volume(i) * gate * m.hourglass(i);
    for (int d = 0; d < 3; ++d) {
      double g = zY[d];
      for (int k = 0; k < layer_fit::kTerms; ++k) g -= a[k] * sums.PY[k][d];
      m.fit_normal_gradient(i, d) = scale * g;
    }
    for (int k = 0; k < layer_fit::kTerms; ++k) m.fit(i, k) = a[k];
    // dE/dq = V_i W_i dphi/dq (W_i the ungated energy density), only where the gate is closing.
    m.fit_normal_gradient(i, 3) =
        slope != 0 ? volume(i) * 0.5 * m.hourglass(i) * control_sum(i, false) * slope : 0.0;
  }
  /// The moments M = sum w P P^T of node i's fit over its intact in-layer bonds (w = V_j /
  /// |xi| each), for its factor: remade only when a bond has broken.
  KOKKOS_INLINE_FUNCTION void fit_moments(int i, double M[layer_fit::kMoments]) const {
    for (auto b = m.bonds.offsets(i), next = b; b < m.interply_begin(i); b = next) {
      next = neighbour_end(i, b);
      const double count = counting_bonds(b, next, false);
      if (count == 0) continue;
      const int j = m.bonds.neighbors(b);
      double P[layer_fit::kTerms], Y[3];
      fit_terms(i, j, P, Y);
      layer_fit::accumulate_moments(count * volume(j) * m.bonds.inv_length(b), P, M);
    }
  }

  /// The control's energy density of node i [J/m^3]: c_i phi_i / 2 (sum w r^2 + lambda |a -
  /// a_0|^2), with the bonds pass 3 has just broken where `with_breaking` (as this step's fit
  /// has them).
  KOKKOS_INLINE_FUNCTION double hourglass_energy(int i, bool with_breaking = false) const {
    const double c = control_modulus(i);
    return c > 0 ? 0.5 * c * control_sum(i, with_breaking) : 0.0;
  }
  /// sum w r^2 + lambda |a - a_0|^2 of node i's fit (m.fit).
  KOKKOS_INLINE_FUNCTION double control_sum(int i, bool with_breaking) const {
    const double* a = &m.fit(i, 0);
    double n[3], sum = 0, trace = 0;
    layer_normal(i, n);
    for (auto b = m.bonds.offsets(i), next = b; b < m.interply_begin(i); b = next) {
      next = neighbour_end(i, b);
      const double count = counting_bonds(b, next, with_breaking);
      if (count == 0) continue;
      double P[layer_fit::kTerms], Y[3];
      fit_terms(i, m.bonds.neighbors(b), P, Y);
      const double r = layer_fit::residual(a, P, transverse(b, n, Y));
      const double w = count * volume(m.bonds.neighbors(b)) * m.bonds.inv_length(b);
      sum += w * r * r;
      for (int k = 0; k < layer_fit::kTerms; ++k) trace += w * P[k] * P[k];
    }
    return sum + layer_fit::regularisation_energy(a, &m.reference_fit(i, 0), trace);
  }

  /// Shear micromodulus tensor (x-y block) of node i: c13 a a^T + c23 b b^T.
  KOKKOS_INLINE_FUNCTION void shear_tensor(int i, double s[4]) const {
    const double c = m.fiber_cos(i), sn = m.fiber_sin(i), c13 = m.shear13(i), c23 = m.shear23(i);
    s[0] = c13 * c * c + c23 * sn * sn;
    s[1] = s[2] = (c13 - c23) * c * sn;
    s[3] = c13 * sn * sn + c23 * c * c;
  }

  /// Node i's frame vectors t and n: this step's, or with `before` the ones pass 4 saved before
  /// this step's breaks changed them.
  KOKKOS_INLINE_FUNCTION void frame_vectors(int i, bool before, double t[3], double n[3]) const {
    for (int d = 0; d < 3; ++d) {
      t[d] = before ? m.frame_before(i, d) : m.layer(i, layer_frame::kT + d);
      n[d] = before ? m.frame_before(i, 3 + d) : m.layer(i, layer_frame::kN + d);
    }
  }
  /// Whether node i's frame holds crack faces (layer_frame::kFaces), now or before the breaks.
  KOKKOS_INLINE_FUNCTION double faces_supported(int i, bool before) const {
    return before ? m.frame_before(i, 6) : m.layer(i, layer_frame::kFaces);
  }
  KOKKOS_INLINE_FUNCTION bool frame_changed(int i) const {
    bool changed = m.frame_before(i, 6) != m.layer(i, layer_frame::kFaces) ||
                   m.frame_before(i, 7) != frame_gate(i);
    for (int d = 0; d < 3; ++d) {
      changed |= m.frame_before(i, d) != m.layer(i, layer_frame::kT + d);
      changed |= m.frame_before(i, 3 + d) != m.layer(i, layer_frame::kN + d);
    }
    return changed;
  }

  /// The frame of the pair i, j (layer_frame.hpp), from the saved frames with `before`.
  KOKKOS_INLINE_FUNCTION layer_frame::PairFrame pair_frame(int i, int j,
                                                           bool before = false) const {
    double ti[3], ni[3], tj[3], nj[3];
    frame_vectors(i, before, ti, ni);
    frame_vectors(j, before, tj, nj);
    layer_frame::PairFrame p = layer_frame::pair_frame(ti, ni, tj, nj);
    p.shear = frame_gate(i, before) * frame_gate(j, before);
    return p;
  }

  /// Interply shear of bond b = i -> j in the pair frame R = [u, w, n]: the tangential stretch
  /// gamma, the u and w components of (R^T Y - R0^T xi) / |xi| (R0 the reference pair frame;
  /// the n component is the normal response's), and tau = phi_i phi_j S gamma, S the mean of
  /// both nodes' shear micromoduli (in-plane block), phi the frames' gates. Where layers curve,
  /// R0^T xi is not quite along n: the energy depends on R^T Y through its u and w components only,
  /// which keeps the frame adjoints' dE/dn = 0.
  KOKKOS_FORCEINLINE_FUNCTION void interply_shear(int i, int j, int pair,
                                                  const layer_frame::PairFrame& p,
                                                  const double yy[3], double il, double gamma[3],
                                                  double tau[3]) const {
    const double sign = lower(i, j) ? 1.0 : -1.0;  // the reference is stored from the lower node
    gamma[0] = (layer_frame::dot3(p.u, yy) - sign * m.interply_reference(pair, 0)) * il;
    gamma[1] = (layer_frame::dot3(p.w, yy) - sign * m.interply_reference(pair, 1)) * il;
    gamma[2] = 0;
    double si[4], sj[4];
    shear_tensor(i, si);
    shear_tensor(j, sj);
    const double gated = 0.5 * p.shear;  // the frames' gates weight the shear energy
    tau[0] = gated * ((si[0] + sj[0]) * gamma[0] + (si[1] + sj[1]) * gamma[1]);
    tau[1] = gated * ((si[2] + sj[2]) * gamma[0] + (si[3] + sj[3]) * gamma[1]);
    tau[2] = 0;
  }

  /// The crack faces of a broken interply pair, bond b = i -> j (yy = y_j - y_i, il = 1 / |xi|)
  /// in its pair frame p. The faces close where the gap along n' falls below its reference z0:
  /// closure e = (n' . Y - z0) sign(z0) / |xi| < 0, Y = y_hi - y_lo from the lower global id as
  /// z0 (set_interply_reference). The energy is the intact pair's in compression, c e^2 |xi| V_i
  /// V_j / 2 (the same stiffness: the stable step holds), taken along n' and not along Y, so
  /// that faces which slide past each other still meet, whatever the in-plane spacing dx (a
  /// node-to-node contact reaches 0.9 of the through-thickness spacing only, and an end-notched
  /// flexure beam's arms fell through each other at 0.5 mm of slip, README "Delamination
  /// growth"). It holds while the pair still stands for two faces of its patch of interface,
  /// and fades out smoothly (cubic steps, so that the force stays the energy's gradient) where
  /// it does not:
  ///  - slip s (the tangential offset from the reference) from dx / 2 to dx: its nodes then face
  ///    other patches, and a frame's error turns into a gap's error s / |xi| times larger;
  ///    dx^2 = (V_i + V_j) / (2 |z0|), one pair per dx^2 of interface;
  ///  - the two nodes' frames apart by 30 to 60 degrees (|m| / 2 and |t_i + t_j| / 2 from cos 15
  ///    to cos 30 degrees): fragments, whose frames say nothing of a face; where a node's layer
  ///    is torn its normal may even turn over, and n' is then undefined;
  ///  - closure e from -1/2 to -1: a node pushed past its partner's face by more than half the
  ///    gap has gone through it (the energy there stays below c |xi| V V / 8).
  /// And it holds only while both nodes' in-layer bonds are all intact (kFaces): a frame turns
  /// by degrees when its node loses a bond, and across a closed, slid interface that turn made
  /// energy (124 J over 90 us of an 800 ft/s shot on the quick panel, a third of the impact
  /// energy); the frame of all bonds, broken or not, which never jumps, is no face's frame once
  /// its neighbours scatter (fragments were flung at 1,000 m/s on the quick stringer). So the
  /// faces' energy is a smooth function of the positions between breaks, and a break at either
  /// node releases it (pass 4b counts that). Node-to-node short-range forces
  /// (contact/short_range_forces.hpp) remain for the rest.
  struct CrackFaces {
    double closure;           // e where the faces meet (e < 0), else 0
    double sign;              // sign(z0) for Y along yy: de / d(n' . yy) = sign / |xi|
    double tangent[2], slip;  // the tangential offset (u, w) from the reference, and s [m]
    double reach;             // dx / 2 [m]
  };
  /// A cubic step from 1 at q <= 0 to 0 at q >= 1, and its derivative.
  KOKKOS_INLINE_FUNCTION static double fade(double q, double& slope) {
    slope = q <= 0 || q >= 1 ? 0.0 : -6 * q * (1 - q);
    return q <= 0 ? 1.0 : (q >= 1 ? 0.0 : 1 - q * q * (3 - 2 * q));
  }
  KOKKOS_INLINE_FUNCTION CrackFaces crack_faces(int i, int j, int pair,
                                                const layer_frame::PairFrame& p, const double yy[3],
                                                double il) const {
    CrackFaces c;
    const double orient = lower(i, j) ? 1.0 : -1.0;  // the reference is stored from the lower node
    const double z0 = m.interply_reference(pair, 2), gap0 = z0 < 0 ? -z0 : z0;
    c.sign = z0 < 0 ? -orient : orient;
    const double e = (c.sign * layer_frame::dot3(p.n, yy) - gap0) * il;
    c.closure = e < 0 && gap0 > 0 && p.inv_t > 0 ? e : 0.0;  // faces need a gap and a frame
    c.tangent[0] = layer_frame::dot3(p.u, yy) - orient * m.interply_reference(pair, 0);
    c.tangent[1] = layer_frame::dot3(p.w, yy) - orient * m.interply_reference(pair, 1);
    c.slip = sqrt_(c.tangent[0] * c.tangent[0] + c.tangent[1] * c.tangent[1]);
    c.reach = gap0 > 0 ? 0.5 * sqrt_(0.5 * (volume(i) + volume(j)) / gap0) : 1.0;
    return c;
  }
  /// The fades' product and its derivatives by slip, closure, |m| and |t_i + t_j|.
  struct Fades {
    double value, by_slip, by_closure, by_normal, by_tangent;
  };
  KOKKOS_INLINE_FUNCTION static Fades fades(const CrackFaces& c, const layer_frame::PairFrame& p) {
    constexpr double kAligned = 0.96592582628906829, kApart = 0.86602540378443865;  // cos 15, 30
    double ds, de, dn, dt;
    const double fs = fade(c.slip / c.reach - 1, ds), fe = fade(-2 * c.closure - 1, de);
    const double fn = fade((kAligned - 0.5 / p.inv_m) / (kAligned - kApart), dn);
    const double ft = fade((kAligned - 0.5 / p.inv_t) / (kAligned - kApart), dt);
    Fades f;
    f.value = fs * fe * fn * ft;
    f.by_slip = ds / c.reach * fe * fn * ft;
    f.by_closure = -2 * de * fs * fn * ft;
    f.by_normal = -0.5 * dn / (kAligned - kApart) * fs * fe * ft;
    f.by_tangent = -0.5 * dt / (kAligned - kApart) * fs * fe * fn;
    return f;
  }
  /// The crack faces' energy of broken pair b = i -> j [J], with the frames before this step's
  /// breaks where `before`.
  KOKKOS_INLINE_FUNCTION double crack_face_energy(int i, int j, std::int64_t b, int pair,
                                                  const double yy[3], bool before = false) const {
    if (!(faces_supported(i, before) > 0 && faces_supported(j, before) > 0)) return 0;
    const double il = m.bonds.inv_length(b);
    const layer_frame::PairFrame p = pair_frame(i, j, before);
    const CrackFaces c = crack_faces(i, j, pair, p, yy, il);
    if (!(c.closure < 0)) return 0;
    return 0.5 * m.micromodulus(b) * c.closure * c.closure * fades(c, p).value * volume(i) *
           volume(j) / il;
  }
  /// Pass 2a for a broken pair lo -> hi: the crack faces' force per V_lo V_hi and frame
  /// derivatives into pair_result, as pair() stores an intact pair's. E = k e^2 Phi / 2, k = c
  /// |xi| V V, Phi the fades' product: dE/de = k (e Phi + e^2 Phi_e / 2) along sign n' / |xi|
  /// (for Y) and sign Y / |xi| (for n'); dE/ds = k e^2 Phi_s / 2 along (t_u u + t_w w) / s (for
  /// Y) and t_u Y / s, t_w Y / s (for u, w); dE/d|m| along n' (for n_lo + n_hi) and -(nsum . u)
  /// nsum / |m| (for u); dE/d|t_lo + t_hi| along u (for t_lo + t_hi).
  KOKKOS_INLINE_FUNCTION void crack_face_forces(int lo, int hi, std::int64_t b, int pair) const {
    double* out = &m.pair_result(pair, 0);
    for (int k = 0; k < 9; ++k) out[k] = 0;
    out[kPairDamage] = 1;
    out[kPairShearEnergy] = 0;
    if (!(faces_supported(lo, false) > 0 && faces_supported(hi, false) > 0)) return;
    double yy[3];
    for (int d = 0; d < 3; ++d) yy[d] = y(hi, d) - y(lo, d);
    const double il = m.bonds.inv_length(b);
    const layer_frame::PairFrame p = pair_frame(lo, hi);
    const CrackFaces c = crack_faces(lo, hi, pair, p, yy, il);
    if (!(c.closure < 0)) return;
    const Fades f = fades(c, p);
    if (!(f.value > 0)) return;  // (the fades' slopes vanish with them)
    const double k = m.micromodulus(b) / il, e = c.closure, half = 0.5 * e * e;  // k per V V
    const double vv = volume(lo) * volume(hi);
    const double normal = k * (e * f.value + half * f.by_closure) * c.sign * il;  // dE/d(n'.Y)
    const double sliding = c.slip > 0 ? k * half * f.by_slip / c.slip : 0.0;
    const double by_m = k * half * f.by_normal, by_t = k * half * f.by_tangent;
    const double along = layer_frame::dot3(p.nsum, p.u);
    double gu[3], gw[3], gn[3];
    for (int d = 0; d < 3; ++d) {
      out[d] = normal * p.n[d] + sliding * (c.tangent[0] * p.u[d] + c.tangent[1] * p.w[d]);
      gn[d] = vv * normal * yy[d];
      gu[d] = vv * (sliding * c.tangent[0] * yy[d] - by_m * along * p.nsum[d] * p.inv_m);
      gw[d] = vv * sliding * c.tangent[1] * yy[d];
    }
    layer_frame::pair_frame_adjoint(p, gu, gw, gn, out + 3, out + 6);
    for (int d = 0; d < 3; ++d) {
      out[3 + d] += vv * by_t * p.u[d];
      out[6 + d] += vv * by_m * p.n[d];
    }
  }

  /// The micro-potential per unit length of an in-layer bond at strain eps (matrix bonds soften
  /// in tension: c / (1 + eps / eps_0)).
  KOKKOS_INLINE_FUNCTION double in_layer_potential(std::int64_t b, int i, double eps) const {
    const double c = m.micromodulus(b), e0 = m.softening(i);
    if (m.family(b) == kMatrixBond && eps > 0) return c * e0 * (eps - e0 * log1p_(eps / e0));
    return 0.5 * c * eps * eps;
  }
  /// Its derivative dw/d eps: c eps, softened to c eps / (1 + eps / eps_0).
  KOKKOS_INLINE_FUNCTION double in_layer_stress(std::int64_t b, int i, double eps) const {
    const double c = m.micromodulus(b), e0 = m.softening(i);
    if (m.family(b) == kMatrixBond && eps > 0) return c * eps / (1 + eps / e0);
    return c * eps;
  }
  KOKKOS_INLINE_FUNCTION static double log1p_(double v) {
#if KOKKOS_VERSION >= 30700
    return Kokkos::log1p(v);
#else
    return Kokkos::Experimental::log1p(v);
#endif
  }

  /// The deformed bond i -> j of bond b: Y = y_j - y_i, its length r, reference length and strain.
  struct Bond {
    int j;
    double yy[3], r, length, eps;
  };
  KOKKOS_INLINE_FUNCTION Bond bond(int i, std::int64_t b) const {
    Bond s;
    s.j = m.bonds.neighbors(b);
    for (int d = 0; d < 3; ++d) s.yy[d] = y(s.j, d) - y(i, d);
    s.r = sqrt_(s.yy[0] * s.yy[0] + s.yy[1] * s.yy[1] + s.yy[2] * s.yy[2]);
    s.length = 1.0 / m.bonds.inv_length(b);
    s.eps = s.r / s.length - 1.0;
    return s;
  }

  /// Pass 2a for node i: each of its interply pairs this rank computes (the ones with j higher,
  /// and those with a ghost j, which another rank owns), oriented from the lower global id.
  /// Adds the pairs' cohesive dissipation to i's breakage energy: a pair with a ghost end is
  /// computed by both ranks, so each counts half.
  KOKKOS_INLINE_FUNCTION void interply_pairs(int i) const {
    double dissipated = 0;
    for (auto b = m.interply_begin(i); b < m.bonds.offsets(i + 1); ++b) {
      const int j = m.bonds.neighbors(b);
      const bool from_i = lower(i, j);
      if (!from_i && j < m.owned) continue;  // j computes it
      const int lo = from_i ? i : j, hi = from_i ? j : i;
      if (m.bonds.broken(b)) {
        crack_face_forces(lo, hi, b, pair_of(i, b));
        continue;
      }
      const double share = j < m.owned ? 1.0 : 0.5;
      dissipated += share * pair(lo, hi, b, pair_of(i, b));
    }
    if (dissipated != 0) m.breakage_energy(i) += dissipated;
  }

  /// One interply pair lo -> hi (global ids lo < hi; b one copy of its bond): normal c_n eps
  /// and the shear in the pair frame, softened by the cohesive law's damage d
  /// (material/interply_cohesive.hpp; opening and shear by 1 - d). Stores the pair's force per
  /// V_lo V_hi, g (force density on lo: g V_hi; on hi: -g V_lo), dE/d(t_lo + t_hi),
  /// dE/d(n_lo + n_hi) (at fixed d the shear energy E_p = (1 - d) gamma . S gamma |xi| V_lo V_hi
  /// / 2 has dE/dR = V_lo V_hi Y (x) tau, tau softened, the same from both ends) and d; a pair
  /// that breaks stores its crack faces' (crack_face_forces).
  /// Returns what the damage's growth released over the step [J] (dissipation()).
  KOKKOS_INLINE_FUNCTION double pair(int lo, int hi, std::int64_t b, int pair) const {
    double yy[3];
    for (int d = 0; d < 3; ++d) yy[d] = y(hi, d) - y(lo, d);
    const double r = sqrt_(yy[0] * yy[0] + yy[1] * yy[1] + yy[2] * yy[2]);
    double* out = &m.pair_result(pair, 0);
    for (int k = 0; k < 9; ++k) out[k] = 0;
    const double before = m.interply_damage(b);  // the same at both copies
    out[kPairDamage] = before;
    out[kPairShearEnergy] = 0;
    if (!(r > 0)) return 0;
    const double il = m.bonds.inv_length(b), eps = r * il - 1.0, inv_r = 1.0 / r;
    const layer_frame::PairFrame p = pair_frame(lo, hi);
    double gamma[3], tau[3];
    interply_shear(lo, hi, pair, p, yy, il, gamma, tau);
    // The cohesive law on the undamaged tractions (onset limits are infinite where failure is
    // off, No Failure: the ratios are then 0).
    const double c = m.micromodulus(b), vi = volume(lo), vj = volume(hi);
    const double opening = eps > 0 ? eps : 0.0, shear = sqrt_(tau[0] * tau[0] + tau[1] * tau[1]);
    const double bond_volumes = 0.5 * vi * vj / il;  // |xi| V_lo V_hi / 2
    const double d = interply_cohesive::damage(
        before, opening / m.limit_tension(b), shear / m.limit_compression(b),
        c * opening * opening * bond_volumes,
        (gamma[0] * tau[0] + gamma[1] * tau[1]) * bond_volumes, m.interply_toughness(pair, 0),
        m.interply_toughness(pair, 1),
        0.5 * (m.mixed_mode_exponent(lo) + m.mixed_mode_exponent(hi)));
    const double keep = d >= 1 ? 0.0 : 1 - d;
    if (d >= 1) {
      m.bonds.broken(b) = 1;
      m.pair_broken(pair) = 1;
      crack_face_forces(lo, hi, b, pair);
      return dissipation(lo, hi, b, pair, p, 1 - before, 0.0, out);
    }
    // Only damage growth releases energy; the others skip the previous step's kinematics.
    const double released = d != before ? dissipation(lo, hi, b, pair, p, 1 - before, keep) : 0.0;
    out[kPairDamage] = d;
    // Opening and shear soften; compression does not.
    const double axial = c * eps * (eps > 0 ? keep : 1.0), scale = axial * inv_r;
    tau[0] *= keep;
    tau[1] *= keep;
    out[kPairShearEnergy] = (gamma[0] * tau[0] + gamma[1] * tau[1]) * bond_volumes;
    double gu[3], gw[3];
    for (int d = 0; d < 3; ++d) {
      out[d] = p.u[d] * tau[0] + p.w[d] * tau[1] + scale * yy[d];
      gu[d] = vi * vj * tau[0] * yy[d];
      gw[d] = vi * vj * tau[1] * yy[d];
    }
    const double gn[3] = {0, 0, 0};
    layer_frame::pair_frame_adjoint(p, gu, gw, gn, out + 3, out + 6);
    return released;
  }

  /// An intact pair lo -> hi's energy [J] at Y = yy in the pair frame p, its opening and shear
  /// kept by `keep` (compression is not), and into g its force per V_lo V_hi, dE/dY / (V V).
  KOKKOS_INLINE_FUNCTION double intact_state(int lo, int hi, std::int64_t b, int pair,
                                             const layer_frame::PairFrame& p, const double yy[3],
                                             double keep, double g[3]) const {
    const double r = sqrt_(yy[0] * yy[0] + yy[1] * yy[1] + yy[2] * yy[2]);
    for (int d = 0; d < 3; ++d) g[d] = 0;
    if (!(r > 0)) return 0;
    const double il = m.bonds.inv_length(b), eps = r * il - 1.0, c = m.micromodulus(b);
    double gamma[3], tau[3];
    interply_shear(lo, hi, pair, p, yy, il, gamma, tau);
    const double normal = eps > 0 ? keep : 1.0;
    for (int d = 0; d < 3; ++d) {
      g[d] = keep * (p.u[d] * tau[0] + p.w[d] * tau[1]) + c * normal * eps * yy[d] / r;
    }
    return 0.5 * (c * normal * eps * eps + keep * (gamma[0] * tau[0] + gamma[1] * tau[1])) *
           volume(lo) * volume(hi) / il;
  }

  /// What a pair's damage growth released over this step as velocity Verlet counts it: the work
  /// of its force, (g0 + g1) . (Y - Y0) V V / 2 (trapezoidal, as velocity Verlet's kinetic
  /// energy changes), from the previous step's positions with the damage then (keep0 = 1 -
  /// d_before) to this step's with keep, less the change of its energy E1 - E0. A pair that
  /// breaks (faces: its crack faces' force per V V) ends with its crack faces' energy and force.
  /// (At a fixed damage it would vanish to the step's order: pair() calls it only where d
  /// grew.) Without the previous positions (or at the first step) Y0 = Y. Both states are
  /// measured in this step's pair frame p; the frame's own forces are left out.
  KOKKOS_INLINE_FUNCTION double dissipation(int lo, int hi, std::int64_t b, int pair,
                                            const layer_frame::PairFrame& p, double keep0,
                                            double keep, const double* faces = nullptr) const {
    double yy[3], y0[3], g0[3], g1[3];
    for (int d = 0; d < 3; ++d) yy[d] = y0[d] = y(hi, d) - y(lo, d);
    if (previous.extent(0) > 0) {
      for (int d = 0; d < 3; ++d) y0[d] = previous(hi, d) - previous(lo, d);
    }
    const double energy0 = intact_state(lo, hi, b, pair, p, y0, keep0, g0);
    double energy;
    if (faces) {
      energy = crack_face_energy(lo, hi, b, pair, yy);
      for (int d = 0; d < 3; ++d) g1[d] = faces[d];
    } else {
      energy = intact_state(lo, hi, b, pair, p, yy, keep, g1);
    }
    double work = 0;
    for (int d = 0; d < 3; ++d) work += (g0[d] + g1[d]) * (yy[d] - y0[d]);
    return 0.5 * work * volume(lo) * volume(hi) - (energy - energy0);
  }

  /// Pass 2b for node i: sums its pairs' forces (broken pairs': their crack faces') into
  /// `force` and their frame derivatives into the node's frame stress Q / V (the adjoints carry
  /// them to dE/dF); copies each pair's damage to its bond copy and marks the copies of the
  /// bonds its neighbours broke in pass 2a.
  KOKKOS_INLINE_FUNCTION void interply_forces(int i, const VectorField& force) const {
    double f[3] = {0, 0, 0}, gt[3] = {0, 0, 0}, gn[3] = {0, 0, 0}, shear_energy = 0;
    const double vi = volume(i);
    for (auto b = m.interply_begin(i); b < m.bonds.offsets(i + 1); ++b) {
      const int pair = pair_of(i, b);
      if (m.pair_broken(pair)) m.bonds.broken(b) = 1;
      m.interply_damage(b) = m.bonds.broken(b) ? 1.0 : m.pair_result(pair, kPairDamage);
      const int j = m.bonds.neighbors(b);
      const double scale = lower(i, j) ? volume(j) : -volume(j);  // g V_j on the lower node
      for (int d = 0; d < 3; ++d) {
        f[d] += scale * m.pair_result(pair, d);
        gt[d] += m.pair_result(pair, 3 + d);
        gn[d] += m.pair_result(pair, 6 + d);
      }
      shear_energy += m.pair_result(pair, kPairShearEnergy);
    }
    for (int d = 0; d < 3; ++d) force(i, d) = f[d];
    // dE/dq: the pairs' gated shear energy phi_i phi_j E by phi_i, times dphi_i/dq.
    double slope;
    const double gate = frame_gate(i, slope);
    double gq = slope != 0 ? shear_energy * slope / gate : 0.0;
    if (m.has_hourglass) {
      for (int d = 0; d < 3; ++d) gn[d] += m.fit_normal_gradient(i, d);
      gq += m.fit_normal_gradient(i, 3);
    }
    double rec[layer_frame::kSlots], q[6];
    for (int k = 0; k < layer_frame::kSlots; ++k) rec[k] = m.layer(i, k);
    layer_frame::node_frame_adjoint(rec, gt, gn, gq, q);
    for (int k = 0; k < 6; ++k) m.frame_stress(i, k) = q[k] / vi;
  }

  /// Pass 3 for node i, in-layer bonds, each neighbour once, added to `force`: with A = 2 k
  /// theta / m, |xi| / r = 1 / (1 + eps) and s = eps / eps_0 for matrix bonds in tension (else
  /// 0), each bond's force density [c eps / (1 + s) + |xi| (A_i + A_j)] e V_j / r, one division
  /// a neighbour. With frames, each bond also carries the frame force (Q_i / V_i + Q_j / V_j) p
  /// w (w its frame weight) of the interply shear energy's dependence on F. With the
  /// zero-energy-mode control (pass 3b, layer_fit.hpp), each bond intact before this step adds
  /// (V_j / |xi|) (c_i r_ij n_i - c_j r_ji n_j), r_ij = n_i . Y - z0 - a_i . P(p) from i's fit
  /// and r_ji = -n_j . Y - z0' - a_j . P(-p) from j's (the frame forces of dE/dn come with the
  /// interply shear's): the bonds pass 3 breaks were in this step's fits.
  template <bool with_frames, bool with_control>
  KOKKOS_INLINE_FUNCTION void in_layer_forces(int i, const VectorField& force) const {
    const double* __restrict pp = m.ply.data();
    const double* __restrict yp = y.data();
    const double* __restrict vol = volume.data();
    const double* __restrict inv_length = m.bonds.inv_length.data();
    const double* __restrict micro = m.micromodulus.data();
    const double* __restrict limit_t = m.limit_tension.data();
    const double* __restrict limit_c = m.limit_compression.data();
    const double* __restrict dterm = m.dilatation_term.data();
    const double* __restrict qp = m.frame_stress.data();
    const double* __restrict layer = m.layer.data();
    const double* __restrict fits = with_control ? m.fit.data() : nullptr;
    const double* __restrict control = m.hourglass.data();
    const Flag* __restrict family = m.family.data();
    const int* __restrict neighbors = m.bonds.neighbors.data();
    Flag* __restrict broken = m.bonds.broken.data();
    constexpr int kRecord = layer_frame::kGateSlope + 1;  // a row of m.layer
    constexpr int kFit = layer_fit::kTerms;
    constexpr double kBroken = layer_frame::kBrokenBondWeight;
    const std::int64_t mid = m.interply_begin(i);
    const double yi0 = yp[3 * i], yi1 = yp[3 * i + 1], yi2 = yp[3 * i + 2];
    const double pi0 = pp[2 * i], pi1 = pp[2 * i + 1];
    const double ai = dterm[i], inv_e0 = 1.0 / m.softening(i), inv_h = 1.0 / m.fit_length;
    double qi[6], ni[3] = {0, 0, 0}, fi[kFit] = {};
    for (int k = 0; k < 6; ++k) qi[k] = with_frames ? qp[6 * i + k] : 0.0;
    const double ci = with_control ? control_modulus(i) : 0.0;
    if (with_control) {
      layer_normal(i, ni);
      for (int k = 0; k < kFit; ++k) fi[k] = fits[kFit * i + k];
    }
    const std::int64_t* __restrict group_bond = m.group_bond.data();
    const double* __restrict reference = with_control ? m.fit_reference.data() : nullptr;
    const std::int64_t first_group = m.group_offsets(i), end_group = m.group_offsets(i + 1);
    double f0 = 0, f1 = 0, f2 = 0;
    PDIMPACT_SIMD8_SUM(f0, f1, f2)
    for (auto k = first_group; k < end_group; ++k) {
      const Group g = group(group_bond, k, mid);
      const std::size_t j = neighbors[g.first];
      const double e0 = yp[3 * j] - yi0, e1 = yp[3 * j + 1] - yi1, e2 = yp[3 * j + 2] - yi2;
      const double r = sqrt_(e0 * e0 + e1 * e1 + e2 * e2);
      const double il = inv_length[g.first];
      const double eps = r * il - 1.0;
      // Irreversible failure; both copies of a bond see the same strain and limits.
      const Flag was0 = broken[g.first], was1 = broken[g.last];
      const bool alive0 = !was0 & (eps <= limit_t[g.first]) & (eps >= limit_c[g.first]) & (r > 0);
      const bool alive1 = !was1 & (eps <= limit_t[g.last]) & (eps >= limit_c[g.last]) & (r > 0);
      if (!alive0 & !was0) broken[g.first] = kBreaking;
      if (!alive1 & !was1) broken[g.last] = kBreaking;
      const double aij = ai + dterm[j];
      const double s0 = (family[g.first] == kMatrixBond) & (eps > 0) ? eps * inv_e0 : 0.0;
      const double s1 = (family[g.last] == kMatrixBond) & (eps > 0) ? eps * inv_e0 : 0.0;
      // The two bonds' stresses over the common denominator (1 + eps)(1 + s0)(1 + s1).
      const double t0 = alive0 ? (micro[g.first] * eps * il + aij * (1.0 + s0)) * (1.0 + s1) : 0.0;
      const double t1 =
          alive1 ? g.second * (micro[g.last] * eps * il + aij * (1.0 + s1)) * (1.0 + s0) : 0.0;
      const double scale = vol[j] * (t0 + t1) / ((1.0 + eps) * (1.0 + s0) * (1.0 + s1));
      f0 += scale * e0;
      f1 += scale * e1;
      f2 += scale * e2;
      const double a0 = pp[2 * j] - pi0, a1 = pp[2 * j + 1] - pi1;
      if (with_frames) {
        // The weights pass 1 gave the frame (this step's breakage follows the frame).
        const double w = ((was0 ? kBroken : 1.0) + g.second * (was1 ? kBroken : 1.0)) * vol[j];
        f0 += w * ((qi[0] + qp[6 * j]) * a0 + (qi[1] + qp[6 * j + 1]) * a1);
        f1 += w * ((qi[2] + qp[6 * j + 2]) * a0 + (qi[3] + qp[6 * j + 3]) * a1);
        f2 += w * ((qi[4] + qp[6 * j + 4]) * a0 + (qi[5] + qp[6 * j + 5]) * a1);
      }
      if (with_control) {
        double P[kFit];
        layer_fit::basis(a0, a1, inv_h, P);
        const double* nj = layer + kRecord * j + layer_frame::kN;
        const double* fj = fits + kFit * j;
        double r_ij = ni[0] * e0 + ni[1] * e1 + ni[2] * e2 - reference[2 * g.first];
        double r_ji = -(nj[0] * e0 + nj[1] * e1 + nj[2] * e2) - reference[2 * g.first + 1];
        for (int q = 0; q < kFit; ++q) {
          r_ij -= fi[q] * P[q];
          r_ji -= fj[q] * (q < 2 ? -P[q] : P[q]);  // P(-p): the linear terms change sign
        }
        const double cj =
            control[j] > 0 ? layer[kRecord * j + layer_frame::kGate] * control[j] : 0.0;
        const double w = ((was0 ? 0.0 : 1.0) + g.second * (was1 ? 0.0 : 1.0)) * vol[j] * il;
        const double a = w * ci * r_ij, c = w * cj * r_ji;
        f0 += a * ni[0] - c * nj[0];
        f1 += a * ni[1] - c * nj[1];
        f2 += a * ni[2] - c * nj[2];
      }
    }
    force(i, 0) += f0;
    force(i, 1) += f1;
    force(i, 2) += f2;
    account_breakage(i);
  }

  /// After pass 3 for node i: what velocity Verlet loses with the bonds it broke this step
  /// (marked kBreaking until pass 4) is added to its breakage energy: each copy half of
  /// what the bond held at the previous step's strain e' plus half its force's work from there,
  /// |xi| V_i V_j [w(e') + w'(e') (e - e') / 2] / 2 (the kick before the break used the force at
  /// e', the one after uses none; at e' = e it is the energy at this step's strain, which
  /// over-counts by about de / e_f when a step strains the bond by de), and the drop of the
  /// node's dilatation energy k theta^2 V_i / 2 as theta loses their part (2 / m) |xi| e V_j.
  KOKKOS_INLINE_FUNCTION void account_breakage(int i) const {
    double lost = 0, dil = 0;
    bool any = false;
    for (auto b = m.bonds.offsets(i); b < m.interply_begin(i); ++b) {
      if (m.bonds.broken(b) != kBreaking) continue;
      any = true;
      const Bond s = bond(i, b);
      double before = s.eps;
      if (previous.extent(0) > 0) {
        double e[3];
        for (int d = 0; d < 3; ++d) e[d] = previous(s.j, d) - previous(i, d);
        before = sqrt_(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) / s.length - 1.0;
      }
      const double vj = volume(s.j);
      lost += 0.5 *
              (in_layer_potential(b, i, before) +
               0.5 * in_layer_stress(b, i, before) * (s.eps - before)) *
              s.length * vj;
      dil += s.length * (s.r - s.length) * vj;
    }
    if (!any) return;
    const double mi = m.weighted_volume(i), theta = m.theta(i);
    const double after = mi > 0 ? theta - 2.0 * dil / mi : 0.0;
    m.breakage_energy(i) +=
        volume(i) * (lost + 0.5 * m.dilatation(i) * (theta * theta - after * after));
  }

  /// Whether pass 3 broke some of node i's in-layer bonds this step.
  KOKKOS_INLINE_FUNCTION bool breaking(int i) const {
    bool any = false;
    for (auto b = m.bonds.offsets(i); b < m.interply_begin(i); ++b) {
      any |= m.bonds.broken(b) == kBreaking;
    }
    return any;
  }

  /// Pass 4a for node i, where pass 3 broke some of its in-layer bonds: they leave its frame's
  /// gradient and its control's fit, which changes, at this step's positions, its control
  /// energy and its pairs' shear energy (not the bonds' own, counted in pass 3). Recomputes its
  /// passes 1 and 1b without them, adds its control energy's drop to its breakage energy (the
  /// pairs' in pass 4b) and marks them broken. (Counted at this step's positions, as the
  /// bonds' own energy was before velocity Verlet's count: to first order in the step.)
  KOKKOS_INLINE_FUNCTION void refit(int i) const {
    if (!breaking(i)) return;
    if (m.interply_begin(i) != m.bonds.offsets(i + 1)) {  // only nodes with pairs have frames
      const double before = hourglass_energy(i, true);
      kinematics(i);
      m.breakage_energy(i) += volume(i) * (before - hourglass_energy(i));
    }
    for (auto b = m.bonds.offsets(i); b < m.interply_begin(i); ++b) {
      if (m.bonds.broken(b) == kBreaking) m.bonds.broken(b) = 1;
    }
  }

  /// An intact pair b = i -> j's shear energy (1 - d) gamma . S gamma |xi| V_i V_j / 2 in the
  /// pair frame p [J].
  KOKKOS_INLINE_FUNCTION double shear_energy(int i, int j, std::int64_t b, int pair,
                                             const layer_frame::PairFrame& p,
                                             const double yy[3]) const {
    const double il = m.bonds.inv_length(b);
    double gamma[3], tau[3];
    interply_shear(i, j, pair, p, yy, il, gamma, tau);
    return 0.5 * (1 - m.interply_damage(b)) * (gamma[0] * tau[0] + gamma[1] * tau[1]) * volume(i) *
           volume(j) / il;
  }

  /// The part of pair b = i -> j's energy that its frames decide [J]: an intact pair's shear, a
  /// broken pair's crack faces; with the frames before this step's breaks where `before`.
  KOKKOS_INLINE_FUNCTION double frame_energy(int i, int j, std::int64_t b, int pair,
                                             const double yy[3], bool before) const {
    if (m.bonds.broken(b)) return crack_face_energy(i, j, b, pair, yy, before);
    return shear_energy(i, j, b, pair, pair_frame(i, j, before), yy);
  }

  /// Pass 4b for node i: half the drop of the frame energy of each of its pairs whose frame
  /// pass 4a changed at either end (the other end counts the other half), into its breakage
  /// energy. Each half is its end's share of energy_density's pair energy.
  KOKKOS_INLINE_FUNCTION void refit_pairs(int i) const {
    double released = 0;
    const bool turned = frame_changed(i);
    for (auto b = m.interply_begin(i); b < m.bonds.offsets(i + 1); ++b) {
      const int j = m.bonds.neighbors(b);
      if (!turned && !frame_changed(j)) continue;
      const Bond s = bond(i, b);
      const int pair = pair_of(i, b);
      released += 0.5 * (frame_energy(i, j, b, pair, s.yy, true) -
                         frame_energy(i, j, b, pair, s.yy, false));
    }
    if (released != 0) m.breakage_energy(i) += released;
  }

  /// Node i's strain energy per unit volume [J/m^3]: half of each bond's (pair's) energy, its
  /// dilatation's and its control's.
  KOKKOS_INLINE_FUNCTION double energy_density(int i) const {
    double w = 0;
    for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
      const bool in_layer = !interply(b);
      if (in_layer && m.bonds.broken(b)) continue;
      const Bond s = bond(i, b);
      const int j = s.j;
      if (in_layer) {
        w += 0.5 * in_layer_potential(b, i, s.eps) * s.length * volume(j);
        continue;
      }
      const int pair = pair_of(i, b);
      double pair_energy;
      if (m.bonds.broken(b)) {
        pair_energy = crack_face_energy(i, j, b, pair, s.yy);
      } else {  // the normal response: opening softens, compression does not
        const double keep = 1 - m.interply_damage(b);
        pair_energy = shear_energy(i, j, b, pair, pair_frame(i, j), s.yy) +
                      0.5 * m.micromodulus(b) * s.eps * s.eps * (s.eps > 0 ? keep : 1.0) *
                          s.length * volume(i) * volume(j);
      }
      w += 0.5 * pair_energy / volume(i);
    }
    return w + 0.5 * m.dilatation(i) * m.theta(i) * m.theta(i) + hourglass_energy(i);
  }
};

/// Pass 1 (and 1b where the zero-energy-mode control is on) for the first `count` nodes.
void kinematics(const LaminaView& v, int count) {
  Kokkos::parallel_for(
      "pdimpact::lamina_kinematics", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { v.kinematics(i); });
}

/// Pass 4 (after pass 3's breaks): what the breaks released through the frames and the fits
/// they change. The frames are saved (ghosts included, as the halo left them), the breaking
/// nodes refit, and the changed frames sent to the ghosts for the pairs' count.
void account_refit(const LaminaView& v, int count, const Halo& halo) {
  // Most steps break nothing: then no frame or fit changes, and the pass (its frame copy, its
  // halo exchange, its pair loop) is skipped on every rank alike.
  std::int64_t breaking = 0;
  Kokkos::parallel_reduce(
      "pdimpact::lamina_breaking_nodes", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, std::int64_t& sum) { sum += v.breaking(i) ? 1 : 0; }, breaking);
  if (comm::sum(breaking) == 0) return;
  const LaminaModel& m = v.m;
  if (m.has_interply) {
    Kokkos::parallel_for(
        "pdimpact::lamina_save_frames", NodeRange(0, static_cast<int>(m.layer.extent(0))),
        KOKKOS_LAMBDA(int i) {
          for (int d = 0; d < 3; ++d) {
            m.frame_before(i, d) = m.layer(i, layer_frame::kT + d);
            m.frame_before(i, 3 + d) = m.layer(i, layer_frame::kN + d);
          }
          m.frame_before(i, 6) = m.layer(i, layer_frame::kFaces);
          m.frame_before(i, 7) = v.frame_gate(i);
        });
  }
  Kokkos::parallel_for(
      "pdimpact::lamina_refit", NodeRange(0, count), KOKKOS_LAMBDA(int i) { v.refit(i); });
  if (!m.has_interply) return;
  halo.exchange(m.layer);
  Kokkos::parallel_for(
      "pdimpact::lamina_refit_pairs", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { v.refit_pairs(i); });
}

/// For each in-layer bond b of an owned node i to a ghost j: its partner copy's
/// fit_reference(c, 0), from j's owner (c: the first of j's in-layer bonds to i). Collective.
template <class HostReference>
void fetch_partner_residuals(const LaminaModel& m, int owned, const Halo& halo,
                             const HostReference& reference) {
  const int ranks = comm::size();
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.offsets);
  auto begin = Kokkos::create_mirror_view_and_copy(HostSpace(), m.interply_begin);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.neighbors);
  auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), m.global_id);
  const int rows = static_cast<int>(id.extent(0));
  std::vector<int> owner(rows, -1);
  for (const auto& h : halo.neighbors()) {
    for (int k = 0; k < h.receive_count; ++k) owner[h.receive_begin + k] = h.rank;
  }
  std::vector<std::vector<std::int64_t>> asked(ranks);  // (ghost's id, owned node's id) pairs
  std::vector<std::vector<std::int64_t>> bond_of(ranks);
  for (int i = 0; i < owned; ++i) {
    for (auto b = offsets(i); b < begin(i); ++b) {
      const int j = neighbors(b);
      if (j < owned) continue;
      asked[owner[j]].insert(asked[owner[j]].end(), {id(j), id(i)});
      bond_of[owner[j]].push_back(b);
    }
  }
  const auto requests = comm::exchange(asked);
  std::vector<std::vector<double>> answers(ranks);
  for (int q = 0; q < ranks; ++q) {
    for (std::size_t k = 0; k < requests[q].size(); k += 2) {
      // Owned rows are in ascending global id.
      const int j = static_cast<int>(
          std::lower_bound(id.data(), id.data() + owned, static_cast<int>(requests[q][k])) -
          id.data());
      double value = 0;
      for (auto c = offsets(j); c < begin(j); ++c) {
        if (id(neighbors(c)) != requests[q][k + 1]) continue;
        value = reference(c, 0);
        break;
      }
      answers[q].push_back(value);
    }
  }
  const auto values = comm::exchange(answers);
  for (int q = 0; q < ranks; ++q) {
    for (std::size_t k = 0; k < bond_of[q].size(); ++k) reference(bond_of[q][k], 1) = values[q][k];
  }
}

/// The zero-energy-mode control's reference state (layer_fit.hpp): the fit of each node's
/// reference bonds (fit_reference and reference_fit still zero) becomes its reference_fit,
/// then each bond's residual and its partner copy's (from the owner where the partner is a
/// ghost). Set-up only, with pass 1 (and so the fit) current on the reference positions.
void set_fit_reference(const LaminaView& v, int count, const Halo& halo) {
  const LaminaModel& m = v.m;
  Kokkos::parallel_for(
      "pdimpact::lamina_fit_reference", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        if (!(m.hourglass(i) > 0)) return;
        double n[3];
        v.layer_normal(i, n);
        for (int k = 0; k < layer_fit::kTerms; ++k) m.reference_fit(i, k) = m.fit(i, k);
        for (auto b = m.bonds.offsets(i); b < m.interply_begin(i); ++b) {
          double P[layer_fit::kTerms], Y[3];
          v.fit_terms(i, m.bonds.neighbors(b), P, Y);
          m.fit_reference(b, 0) = layer_fit::residual(&m.fit(i, 0), P, layer_frame::dot3(n, Y));
        }
      });
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.offsets);
  auto begin = Kokkos::create_mirror_view_and_copy(HostSpace(), m.interply_begin);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.neighbors);
  auto reference = Kokkos::create_mirror_view_and_copy(HostSpace(), m.fit_reference);
  for (int i = 0; i < count; ++i) {
    for (auto b = offsets(i); b < begin(i); ++b) {
      const int j = neighbors(b);
      for (auto c = offsets(j); c < begin(j); ++c) {  // none where j is a ghost
        if (neighbors(c) != i) continue;              // copies of one neighbour share its geometry
        reference(b, 1) = reference(c, 0);
        break;
      }
    }
  }
  fetch_partner_residuals(m, count, halo, reference);
  Kokkos::deep_copy(m.fit_reference, reference);
  halo.exchange(m.reference_fit);
}

}  // namespace

void compute_lamina_forces(const LaminaModel& model, const VectorField& x, const VectorField& y,
                           const ScalarField& volume, const VectorField& force, int count,
                           const Halo& halo, const VectorField& previous) {
  const LaminaView v{model, x, y, volume, previous};
  kinematics(v, count);
  halo.exchange(model.dilatation_term);
  if (model.has_interply) halo.exchange(model.layer);
  if (model.has_hourglass) halo.exchange(model.fit);
  Kokkos::parallel_for(
      "pdimpact::lamina_interply_pairs", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { v.interply_pairs(i); });
  Kokkos::parallel_for(
      "pdimpact::lamina_interply_forces", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { v.interply_forces(i, force); });
  if (model.has_interply) halo.exchange(model.frame_stress);
  if (model.has_hourglass) {  // (the control needs frames: it implies interply bonds)
    Kokkos::parallel_for(
        "pdimpact::lamina_in_layer_forces", NodeRange(0, count),
        KOKKOS_LAMBDA(int i) { v.in_layer_forces<true, true>(i, force); });
  } else if (model.has_interply) {
    Kokkos::parallel_for(
        "pdimpact::lamina_in_layer_forces", NodeRange(0, count),
        KOKKOS_LAMBDA(int i) { v.in_layer_forces<true, false>(i, force); });
  } else {
    Kokkos::parallel_for(
        "pdimpact::lamina_in_layer_forces", NodeRange(0, count),
        KOKKOS_LAMBDA(int i) { v.in_layer_forces<false, false>(i, force); });
  }
  account_refit(v, count, halo);
}

void set_interply_reference(LaminaModel& model, const VectorField& x, const ScalarField& volume,
                            int count, const Halo& halo) {
  // The kinematics on the reference configuration give the reference layer frames.
  const LaminaView v{model, x, x, volume, VectorField()};
  Kokkos::parallel_for(
      "pdimpact::lamina_kinematics", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { v.kinematics(i); });
  halo.exchange(model.layer);  // a ghost's frame, for the pairs it ends
  if (model.has_hourglass) set_fit_reference(v, count, halo);
  const auto reference = model.interply_reference;
  Kokkos::parallel_for(
      "pdimpact::lamina_interply_reference", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        const LaminaModel& m = v.m;
        for (auto b = m.interply_begin(i); b < m.bonds.offsets(i + 1); ++b) {
          const int j = m.bonds.neighbors(b);
          // From the lower end; the upper one where the lower is a ghost (one writer a pair).
          const bool from_i = v.lower(i, j);
          if (!from_i && j < count) continue;
          const int lo = from_i ? i : j, hi = from_i ? j : i;
          const layer_frame::PairFrame p = v.pair_frame(lo, hi);
          double xi[3];
          for (int d = 0; d < 3; ++d) xi[d] = x(hi, d) - x(lo, d);
          const int pair = v.pair_of(i, b);
          reference(pair, 0) = layer_frame::dot3(p.u, xi);
          reference(pair, 1) = layer_frame::dot3(p.w, xi);
          reference(pair, 2) = layer_frame::dot3(p.n, xi);
        }
      });
}

void compute_lamina_energy_density(const LaminaModel& model, const VectorField& x,
                                   const VectorField& y, const ScalarField& volume,
                                   const ScalarField& energy, int count, const Halo& halo) {
  const LaminaView v{model, x, y, volume, VectorField()};
  kinematics(v, count);
  if (model.has_interply) halo.exchange(model.layer);
  Kokkos::parallel_for(
      "pdimpact::lamina_energy", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { energy(i) = v.energy_density(i); });
}

double lamina_strain_energy(const LaminaModel& model, const VectorField& x, const VectorField& y,
                            const ScalarField& volume, int count, const Halo& halo) {
  ScalarField w("pdimpact::lamina_energy_density", count);
  compute_lamina_energy_density(model, x, y, volume, w, count, halo);
  double total = 0;
  Kokkos::parallel_reduce(
      "pdimpact::lamina_total_energy", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& s) { s += w(i) * volume(i); }, total);
  return total;
}

namespace {

/// Node i's stiffness per volume on its bonds for the stable step [N/m^4]: each bond's own
/// stiffness (interply bonds at least their shear micromodulus; in-layer bonds with the
/// zero-energy-mode control's bound, layer_fit.hpp) and a bound for the dilatation term.
KOKKOS_INLINE_FUNCTION double lamina_node_stiffness(const LaminaModel& m, const ScalarField& volume,
                                                    int i) {
  double sum = 0, moment = 0;
  for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
    const int j = m.bonds.neighbors(b);
    double c = m.micromodulus(b);
    if (m.family(b) == kInterplyBond) {
      const double s = m.shear13(i) > m.shear23(i) ? m.shear13(i) : m.shear23(i);
      c = c > s ? c : s;
    } else {
      moment += volume(j) / m.bonds.inv_length(b);
      c += m.hourglass(i) + m.hourglass(j);
    }
    sum += volume(j) * c * m.bonds.inv_length(b);
  }
  const double mi = m.weighted_volume(i);
  const double k = m.dilatation(i) < 0 ? -m.dilatation(i) : m.dilatation(i);
  if (mi > 0) sum += 8.0 * k * moment * moment / (mi * mi);
  return sum;
}

}  // namespace

double lamina_stable_time_step(const LaminaModel& model, const ScalarField& density,
                               const ScalarField& volume, int count, double node_spring,
                               double extra_per_volume, const ScalarField& extra_per_node) {
  const LaminaModel m = model;
  const bool has_extra = extra_per_node.extent(0) > 0;
  double dt = std::numeric_limits<double>::infinity();
  Kokkos::parallel_reduce(
      "pdimpact::lamina_stable_time_step", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& low) {
        double sum = lamina_node_stiffness(m, volume, i);
        sum += node_spring / volume(i) + extra_per_volume;
        if (has_extra) sum += extra_per_node(i);
        if (sum > 0) {
          const double dt_i = sqrt_(2.0 * density(i) / sum);
          low = dt_i < low ? dt_i : low;
        }
      },
      Kokkos::Min<double>(dt));
  return dt;
}

void compute_lamina_node_stiffness(const LaminaModel& model, const ScalarField& volume,
                                   const ScalarField& stiffness, int count) {
  const LaminaModel m = model;
  Kokkos::parallel_for(
      "pdimpact::lamina_node_stiffness", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { stiffness(i) = lamina_node_stiffness(m, volume, i); });
}

double lamina_max_node_stiffness(const LaminaModel& model, const ScalarField& volume, int count) {
  const LaminaModel m = model;
  double k = 0;
  Kokkos::parallel_reduce(
      "pdimpact::lamina_max_node_stiffness", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& high) {
        double sum = 0;
        for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
          sum += volume(m.bonds.neighbors(b)) * m.micromodulus(b) * m.bonds.inv_length(b);
        }
        high = sum * volume(i) > high ? sum * volume(i) : high;
      },
      Kokkos::Max<double>(k));
  return k;
}

}  // namespace pdimpact
