#include "pdimpact/material/lamina_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "pdimpact/core/device_array.hpp"
#include "pdimpact/core/error.hpp"
#include "pdimpact/material/interply_cohesive.hpp"

namespace pdimpact {

namespace {

struct InLayerBond {
  std::uint8_t family;
  double micromodulus, tension, compression;
};

/// A node layer's bond constants: a calibration per fibre angle of its mix (the one angle of a
/// layer smeared by angle), and the layer-wide constants they give.
struct LayerConstants {
  struct Part {
    double weight;  // thickness share
    double angle;   // fibre angle in the layer's plane coordinates [rad]
    lamina_model::BondConstants constants;
  };
  std::vector<Part> parts;
  double dilatation = 0, normal = 0, shear13 = 0, shear23 = 0;  // shear axes: the frame's

  LayerConstants() = default;
  /// frame_angle: the axis the layer frame (and shear13) follows: the fibre of a one-angle layer.
  LayerConstants(std::vector<Part> mix, double frame_angle) : parts(std::move(mix)) {
    if (parts.size() == 1) {
      const auto& c = parts[0].constants;
      dilatation = c.dilatation;
      normal = c.normal;
      shear13 = c.shear13;
      shear23 = c.shear23;
      return;
    }
    // A mix of plies: the in-plane terms add (the plies strain together); through the thickness
    // the plies are stacked, so their transverse shear compliances add (Reuss), each ply's
    // shear along the frame's axes from its G13 along and G23 across its fibre. E33 is the
    // same for every angle.
    double compliance13 = 0, compliance23 = 0;
    for (const auto& p : parts) {
      const double c = std::cos(p.angle - frame_angle), s = std::sin(p.angle - frame_angle);
      dilatation += p.weight * p.constants.dilatation;
      compliance13 += p.weight / (p.constants.shear13 * c * c + p.constants.shear23 * s * s);
      compliance23 += p.weight / (p.constants.shear13 * s * s + p.constants.shear23 * c * c);
    }
    normal = parts[0].constants.normal;
    shear13 = 1 / compliance13;
    shear23 = 1 / compliance23;
  }

  /// The in-layer bonds along (d0, d1) in plane coordinates: each ply of the mix adds its fibre
  /// micromodulus C_f where the bond lies along its fibre, else its matrix one m0 + m2 cos^2 phi.
  /// The fibre parts make a fibre bond (failing at the fibre strains) and the matrix parts a
  /// matrix bond (failing at their limits: across a fibre e_mt0 / e_mc0, at 45 degrees
  /// +-e_ms0/2, as they see half the engineering shear strain; averaged with the parts'
  /// micromoduli as weights where plies differ). In a mixed layer a bond along one ply's fibre
  /// also crosses the others', so it is stored twice, as a fibre and a matrix bond, and the
  /// matrix cracks of the other plies can form without the fibres failing (a bond along no
  /// fibre is stored as two halves). A one-angle layer has one bond per neighbour, either kind.
  std::vector<InLayerBond> in_layer_bonds(double d0, double d1, const LaminaMaterial& mat) const {
    const double length = std::hypot(d0, d1);
    double fiber = 0, matrix = 0, tension = 0, compression = 0;  // sums of c, c e_t, c e_c
    double part_tension = 0, part_compression = 0;               // the last matrix part's limits
    int matrix_parts = 0;
    for (const auto& p : parts) {
      const double along = (d0 * std::cos(p.angle) + d1 * std::sin(p.angle)) / length;  // cos(phi)
      if (std::fabs(std::fabs(along) - 1.0) < 1e-9) {
        fiber += p.weight * p.constants.fiber;
        continue;
      }
      const double c = p.weight * (p.constants.matrix0 + p.constants.matrix2 * along * along);
      const bool across = std::fabs(along) < 0.5;  // 90 degrees to the fibre, else 45
      part_tension = across ? mat.matrix_tension : 0.5 * mat.matrix_shear;
      part_compression = across ? mat.matrix_compression : -0.5 * mat.matrix_shear;
      matrix += c;
      tension += c * part_tension;
      compression += c * part_compression;
      ++matrix_parts;
    }
    std::vector<InLayerBond> bonds;
    if (fiber > 0) bonds.push_back({kFiberBond, fiber, mat.fiber_tension, mat.fiber_compression});
    if (parts.size() == 1) {  // its limits themselves (c e / c would round them)
      if (matrix_parts == 1) bonds.push_back({kMatrixBond, matrix, part_tension, part_compression});
      return bonds;
    }
    const InLayerBond cracks{kMatrixBond, matrix, tension / matrix, compression / matrix};
    if (fiber > 0) {
      bonds.push_back(cracks);
    } else {
      // Every neighbour of a mixed layer holds two bonds: the dilatation and the layer
      // gradient weigh each stored bond, and equal weights keep them those of the calibration.
      bonds.push_back({cracks.family, 0.5 * matrix, cracks.tension, cracks.compression});
      bonds.push_back(bonds.back());
    }
    return bonds;
  }
};

/// The skin-stringer bondlines: each flange node of a hat's innermost layer paired with the
/// nearest node (in x-y) of a laminate plate's top layer right below it, one pair per flange
/// node, so one interply bond per dx^2 of bonded area. Returned as (min, max) node pairs.
template <class X, class Offsets, class Neighbors, class Ints>
std::set<std::pair<int, int>> bondline_pairs(const X& x, const Offsets& offsets,
                                             const Neighbors& neighbors, const Ints& region,
                                             const Ints& layer, const std::vector<Region>& regions,
                                             int n) {
  std::set<std::pair<int, int>> pairs;
  for (int j = 0; j < n; ++j) {
    const Region& g = regions[region(j)];
    if (!g.hat() || layer(j) != g.counts[2] - 1) continue;
    const double tj = g.layer_thickness[layer(j)];
    int best = -1;
    double best_d2 = 0;
    for (auto b = offsets(j); b < offsets(j + 1); ++b) {
      const int i = neighbors(b);
      const Region& h = regions[region(i)];
      if (h.laminate < 0 || h.hat() || layer(i) != 0) continue;
      const double gap = 0.5 * (tj + h.layer_thickness[0]);
      const double dz = x(j, 2) - x(i, 2);
      if (std::fabs(dz - gap) > 0.01 * gap) continue;  // only the flat flange rests on the skin
      const double d2 =
          (x(j, 0) - x(i, 0)) * (x(j, 0) - x(i, 0)) + (x(j, 1) - x(i, 1)) * (x(j, 1) - x(i, 1));
      if (d2 > 0.25 * g.spacing[0] * g.spacing[0] * (1 + 1e-9)) continue;
      if (best < 0 || d2 < best_d2 || (d2 == best_d2 && i < best)) {
        best = i;
        best_d2 = d2;
      }
    }
    if (best >= 0) pairs.insert({std::min(best, j), std::max(best, j)});
  }
  return pairs;
}

}  // namespace

NodeProperties lamina_properties(const Nodes& nodes, const LaminaModel& model,
                                 const std::vector<LaminaMaterial>& laminae,
                                 const std::vector<Region>& regions) {
  const int n = nodes.count;
  auto region = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.region);
  std::vector<double> density(n), stiffness(n), stretch(n, std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i) {
    stiffness[i] = 0;
    density[i] = 0;
    if (regions[region(i)].laminate < 0) continue;  // a PMB node of a mixed deck
    density[i] = laminae[regions[region(i)].material].density;
    for (const auto& report : model.calibrations) {
      if (report.region == regions[region(i)].name && report.calibration.constants.matrix0 > 0) {
        stiffness[i] = report.calibration.constants.matrix0;
      }
    }
  }
  NodeProperties p;
  p.density = to_device(density, "pdimpact::density");
  p.stiffness = to_device(stiffness, "pdimpact::stiffness");
  p.critical_stretch = to_device(stretch, "pdimpact::critical_stretch");
  return p;
}

void disable_failure(LaminaModel& model, const IndexField& nodes, int count) {
  FlagField marked("pdimpact::no_failure", count);
  Kokkos::parallel_for(
      "pdimpact::mark_no_failure", NodeRange(0, static_cast<int>(nodes.extent(0))),
      KOKKOS_LAMBDA(int k) { marked(nodes(k)) = 1; });
  const auto offsets = model.bonds.offsets;
  const auto neighbors = model.bonds.neighbors;
  const auto tension = model.limit_tension;
  const auto compression = model.limit_compression;
  const auto family = model.family;
  const double inf = std::numeric_limits<double>::infinity();
  Kokkos::parallel_for(
      "pdimpact::no_failure", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        for (auto b = offsets(i); b < offsets(i + 1); ++b) {
          if (!marked(i) && !marked(neighbors(b))) continue;
          tension(b) = inf;
          // Interply bonds keep their shear limit in the compression slot: make it infinite too.
          compression(b) = family(b) == kInterplyBond ? inf : -inf;
        }
      });
}

std::int64_t delaminate(LaminaModel& model, const IndexField& nodes, int count) {
  FlagField marked("pdimpact::delaminated", count);
  Kokkos::parallel_for(
      "pdimpact::mark_delaminated", NodeRange(0, static_cast<int>(nodes.extent(0))),
      KOKKOS_LAMBDA(int k) { marked(nodes(k)) = 1; });
  const auto offsets = model.bonds.offsets;
  const auto begin = model.interply_begin;
  const auto neighbors = model.bonds.neighbors;
  const auto broken = model.bonds.broken;
  const auto damage = model.interply_damage;
  std::int64_t cut = 0;
  Kokkos::parallel_reduce(
      "pdimpact::delaminate", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, std::int64_t& sum) {
        if (!marked(i)) return;
        for (auto b = begin(i); b < offsets(i + 1); ++b) {
          if (!marked(neighbors(b)) || broken(b)) continue;
          broken(b) = 1;
          damage(b) = 1;
          ++sum;
        }
      },
      cut);
  return cut;
}

LaminaModel build_lamina_model(const Nodes& nodes, const BondList& full,
                               const std::vector<Region>& regions,
                               const std::vector<LaminaMaterial>& laminae, double horizon,
                               const std::string& file, const PartExchange& exchange) {
  const int n = nodes.count;
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.x);
  auto volume = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.volume);
  auto region = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.region);
  auto layer = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.layer);
  auto angle = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.fiber_angle);
  auto ply = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.ply);
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), full.offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), full.neighbors);
  auto inv_length = Kokkos::create_mirror_view_and_copy(HostSpace(), full.inv_length);

  LaminaModel model;
  // Calibrate each distinct layer geometry (spacing, thickness, fibre angle) once.
  std::map<std::tuple<int, int>, LayerConstants> by_layer;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Region& g = regions[r];
    if (g.laminate < 0) continue;
    if (std::fabs(g.spacing[0] - g.spacing[1]) > 1e-9 * g.spacing[0]) {
      throw InputError(file, "Regions/" + g.name, "a Laminate region needs equal x and y spacing");
    }
    std::map<std::pair<long, long>, lamina_model::Calibration> cache;
    for (int k = 0; k < g.counts[2]; ++k) {
      std::vector<laminate::AngleShare> mix = g.layer_mix;
      if (mix.empty()) mix.push_back({g.layer_angle[k], 1.0});
      std::vector<LayerConstants::Part> parts;
      for (const auto& share : mix) {
        const std::pair<long, long> key{std::lround(g.layer_thickness[k] * 1e12),
                                        std::lround(share.angle * 1e9)};
        if (!cache.count(key)) {
          // The calibration works in the lattice's frame: the fibre relative to the lattice.
          const lamina_model::FamilyGeometry family{g.spacing[0], g.layer_thickness[k], horizon,
                                                    share.angle - g.lattice_angle};
          const auto cal = lamina_model::calibrate(family, laminae[g.material]);
          if (!cal.solved || !cal.positive || !cal.definite) {
            throw InputError(file, "Regions/" + g.name,
                             "layer " + std::to_string(k) + " (fibre " +
                                 std::to_string(share.angle * 180 / 3.14159265358979323846) +
                                 " deg) cannot be calibrated: " + cal.note);
          }
          cache[key] = cal;
          model.calibrations.push_back(
              {g.name, k, std::round(share.angle * 180 / 3.14159265358979323846 * 1e6) / 1e6, cal});
        }
        parts.push_back({share.fraction, share.angle, cache[key].constants});
      }
      by_layer[{static_cast<int>(r), k}] = LayerConstants(parts, g.layer_angle[k]);
    }
  }

  std::vector<double> k_node(n, 0), m_node(n, 0), s13(n, 0), s23(n, 0), fc(n, 1), fs(n, 0),
      eps0(n, 1), tau(n, 0), eta(n, 1);
  for (int i = 0; i < n; ++i) {
    if (layer(i) < 0) continue;
    const auto& c = by_layer.at({region(i), layer(i)});
    k_node[i] = c.dilatation;
    s13[i] = c.shear13;
    s23[i] = c.shear23;
    fc[i] = std::cos(angle(i));
    fs[i] = std::sin(angle(i));
    eps0[i] = laminae[regions[region(i)].material].softening_strain;
    tau[i] = laminae[regions[region(i)].material].rate_time;
    eta[i] = laminae[regions[region(i)].material].mixed_mode_exponent;
  }
  const auto bondline = bondline_pairs(x, offsets, neighbors, region, layer, regions, n);
  // Keep the model's families; classify and give each bond its micromodulus.
  std::vector<std::int64_t> new_offsets(n + 1, 0);
  std::vector<int> new_neighbors;
  std::vector<double> new_inv_length, micro, limit_t, limit_c;
  double strength[4] = {1e300, 0, 1e300, 0};  // effective N min, max, S min, max
  std::vector<Flag> family;
  std::vector<std::int64_t> interply_begin(n, 0);
  for (int i = 0; i < n; ++i) {
    new_offsets[i] = static_cast<std::int64_t>(new_neighbors.size());
    interply_begin[i] = new_offsets[i];
    if (layer(i) < 0) continue;
    const auto& ci = by_layer.at({region(i), layer(i)});
    const double dx = regions[region(i)].spacing[0];
    const LaminaMaterial& mat = laminae[regions[region(i)].material];
    // In-layer bonds first, then interply ones, so the kernels run two tight loops.
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) interply_begin[i] = static_cast<std::int64_t>(new_neighbors.size());
      for (auto b = offsets(i); b < offsets(i + 1); ++b) {
        const int j = neighbors(b);
        const bool bonded_across = bondline.count({std::min(i, j), std::max(i, j)}) > 0;
        if ((region(j) != region(i) && !bonded_across) || layer(j) < 0) continue;
        const bool same_layer = region(j) == region(i) && layer(j) == layer(i);
        if (same_layer == (pass == 1)) continue;
        // In the layers' own plane coordinates: a curved layer is classified as if flat.
        const double d[2] = {ply(j, 0) - ply(i, 0), ply(j, 1) - ply(i, 1)};
        const double r = 1.0 / inv_length(b);
        // Stores a bond i -> j of this neighbour pair.
        auto keep = [&](std::uint8_t f, double c, double tension, double compression) {
          new_neighbors.push_back(j);
          new_inv_length.push_back(inv_length(b));
          micro.push_back(c);
          family.push_back(f);
          limit_t.push_back(tension);
          limit_c.push_back(compression);
        };
        if (same_layer) {
          for (const auto& bond : ci.in_layer_bonds(d[0], d[1], mat)) {
            keep(bond.family, bond.micromodulus, bond.tension, bond.compression);
            m_node[i] += r * r * volume(j);
          }
        } else if (bonded_across || (std::abs(layer(j) - layer(i)) == 1 &&
                                     std::fabs(d[0]) < 1e-6 * dx && std::fabs(d[1]) < 1e-6 * dx)) {
          const auto& cj = by_layer.at({region(j), layer(j)});
          // c_n = E33 / (dx^2 t^2) per layer; between layers of thicknesses t_i, t_j the gap's
          // stiffness E33 / gap per area needs E33 / (dx^2 t_i t_j): the geometric mean.
          const double c = std::sqrt(ci.normal * cj.normal);
          // The cohesive law (interply_cohesive.hpp), one vertical pair per A = dx^2 of
          // interface: penalties K = c V_i V_j / (A |xi|) (E33 / t), onset at the effective
          // strengths, toughness G A.
          const double area = dx * dx, vv = volume(i) * volume(j);
          const double shear_micro =
              0.5 * std::max(ci.shear13 + cj.shear13, ci.shear23 + cj.shear23);
          const double n_eff = interply_cohesive::effective_strength(
              mat.interlaminar_normal_strength, mat.mode_I_toughness, mat.E33, dx,
              mat.cohesive_zone_pairs, c * vv / (area * r));
          const double s_eff = interply_cohesive::effective_strength(
              mat.interlaminar_shear_strength, mat.mode_II_toughness, mat.E33, dx,
              mat.cohesive_zone_pairs, shear_micro * vv / (area * r));
          strength[0] = std::min(strength[0], n_eff);
          strength[1] = std::max(strength[1], n_eff);
          strength[2] = std::min(strength[2], s_eff);
          strength[3] = std::max(strength[3], s_eff);
          keep(kInterplyBond, c, n_eff * area / (c * vv), s_eff * area / vv);
        }
      }
    }
  }
  new_offsets[n] = static_cast<std::int64_t>(new_neighbors.size());
  // Each laminate region's node layers, numbered across regions: the keys of the maxima below,
  // the same on every rank whatever nodes it holds.
  std::vector<int> first_layer(regions.size(), 0);
  int layers = 0;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    first_layer[r] = layers;
    if (regions[r].laminate >= 0) layers += regions[r].counts[2];
  }
  auto layer_key = [&](int i) { return first_layer[region(i)] + layer(i); };
  // The owners' values of a per-node quantity in the ghost rows (on every rank alike: the
  // exchange pairs each rank with its neighbours).
  auto complete_ghosts = [&](std::vector<double>& values, const char* label) {
    const ScalarField field = to_device(values, label);
    exchange.ghosts(field);
    const auto host = Kokkos::create_mirror_view_and_copy(HostSpace(), field);
    values.assign(host.data(), host.data() + n);
  };
  {
    std::vector<double> range{-strength[0], strength[1], -strength[2], strength[3]};
    exchange.max(range);
    strength[0] = -range[0];
    strength[1] = range[1];
    strength[2] = -range[2];
    strength[3] = range[3];
  }
  complete_ghosts(m_node, "pdimpact::lamina_weighted_volume");
  auto any_rank = [&](bool here) {
    std::vector<double> v{here ? 1.0 : 0.0};
    exchange.max(v);
    return v[0] > 0;
  };

  model.bonds.offsets = to_device(new_offsets, "pdimpact::lamina_offsets");
  model.bonds.neighbors = to_device(new_neighbors, "pdimpact::lamina_neighbors");
  model.bonds.inv_length = to_device(new_inv_length, "pdimpact::lamina_inv_length");
  model.bonds.broken = FlagField("pdimpact::lamina_broken", new_neighbors.size());
  model.family = to_device(family, "pdimpact::lamina_family");
  model.interply_begin = to_device(interply_begin, "pdimpact::lamina_interply_begin");
  // Surface correction, per family: a node near an edge misses part of its in-layer family;
  // scale its fibre and matrix bonds by (interior moment / own moment) of that family, with
  // sum c |xi| V as the moment and the largest moment in the node's layer as the interior one.
  // A bond takes the mean factor of its two ends, so both copies stay equal.
  {
    std::vector<double> moment[2] = {std::vector<double>(n, 0), std::vector<double>(n, 0)};
    std::vector<double> interior(2 * static_cast<std::size_t>(layers), 0);  // per layer, family
    for (int i = 0; i < n; ++i) {
      for (auto b = new_offsets[i]; b < new_offsets[i + 1]; ++b) {
        if (family[b] == kInterplyBond) continue;
        moment[family[b] - 1][i] += micro[b] / new_inv_length[b] * volume(new_neighbors[b]);
      }
      if (layer(i) < 0) continue;
      for (int f = 0; f < 2; ++f) {
        double& best = interior[2 * layer_key(i) + f];
        best = std::max(best, moment[f][i]);
      }
    }
    exchange.max(interior);
    complete_ghosts(moment[0], "pdimpact::lamina_fiber_moment");
    complete_ghosts(moment[1], "pdimpact::lamina_matrix_moment");
    for (int i = 0; i < n; ++i) {
      for (auto b = new_offsets[i]; b < new_offsets[i + 1]; ++b) {
        if (family[b] == kInterplyBond) continue;
        const int f = family[b] - 1, j = new_neighbors[b];
        const double gi = interior[2 * layer_key(i) + f] / moment[f][i];
        const double gj = interior[2 * layer_key(j) + f] / moment[f][j];
        micro[b] *= 0.5 * (gi + gj);
      }
    }
  }
  model.micromodulus = to_device(micro, "pdimpact::lamina_micromodulus");
  // The zero-energy-mode control's modulus (solver/layer_fit.hpp): c_i = beta G_t / S with
  // G_t = (G13 + G23) / 2 and S = sum V_j (|p|^2 / 2) / |xi| over an interior in-layer family
  // (the largest in the node's layer): beta times the transverse shear modulus, for the modes
  // a quadratic misses.
  {
    std::vector<double> moment(n, 0), c(n, 0);
    std::vector<double> interior(layers, 0);  // per layer: the largest moment
    for (int i = 0; i < n; ++i) {
      if (layer(i) < 0) continue;
      for (auto b = new_offsets[i]; b < interply_begin[i]; ++b) {
        const int j = new_neighbors[b];
        const double d0 = ply(j, 0) - ply(i, 0), d1 = ply(j, 1) - ply(i, 1);
        moment[i] += volume(j) * 0.5 * (d0 * d0 + d1 * d1) * new_inv_length[b];
      }
      double& best = interior[layer_key(i)];
      best = std::max(best, moment[i]);
    }
    exchange.max(interior);
    for (int i = 0; i < n; ++i) {
      if (layer(i) < 0) continue;
      const LaminaMaterial& mat = laminae[regions[region(i)].material];
      const double s = interior[layer_key(i)];
      const bool stacked = interply_begin[i] < new_offsets[i + 1];  // has a frame
      if (s > 0 && stacked) c[i] = mat.hourglass_stiffness * 0.5 * (mat.G13 + mat.G23) / s;
    }
    complete_ghosts(c, "pdimpact::lamina_hourglass");
    model.hourglass = to_device(c, "pdimpact::lamina_hourglass");
    model.has_hourglass = any_rank(std::any_of(c.begin(), c.end(), [](double v) { return v > 0; }));
    model.fit_length = horizon;
    model.fit = Kokkos::View<double* [5], Kokkos::LayoutRight, MemSpace>("pdimpact::lamina_fit", n);
    model.fit_normal_gradient = Kokkos::View<double* [4], Kokkos::LayoutRight, MemSpace>(
        "pdimpact::lamina_fit_normal_gradient", n);
    model.fit_factor =
        Kokkos::View<double* [17], Kokkos::LayoutRight, MemSpace>("pdimpact::lamina_fit_factor", n);
    model.reference_fit = Kokkos::View<double* [5], Kokkos::LayoutRight, MemSpace>(
        "pdimpact::lamina_reference_fit", n);
    model.fit_reference = PlaneField("pdimpact::lamina_fit_reference", new_neighbors.size());
  }
  model.limit_tension = to_device(limit_t, "pdimpact::lamina_limit_tension");
  model.limit_compression = to_device(limit_c, "pdimpact::lamina_limit_compression");
  model.dilatation = to_device(k_node, "pdimpact::lamina_dilatation");
  model.weighted_volume = to_device(m_node, "pdimpact::lamina_weighted_volume");
  model.shear13 = to_device(s13, "pdimpact::lamina_shear13");
  model.shear23 = to_device(s23, "pdimpact::lamina_shear23");
  model.fiber_cos = to_device(fc, "pdimpact::fiber_cos");
  model.fiber_sin = to_device(fs, "pdimpact::fiber_sin");
  model.ply = nodes.ply;
  model.bondline_bonds = static_cast<std::int64_t>(bondline.size());
  model.softening = to_device(eps0, "pdimpact::lamina_softening");
  model.rate_time = to_device(tau, "pdimpact::lamina_rate_time");
  model.mixed_mode_exponent = to_device(eta, "pdimpact::lamina_mixed_mode_exponent");
  model.interply_damage = ScalarField("pdimpact::lamina_interply_damage", new_neighbors.size());
  if (strength[1] > 0) {
    model.normal_strength_min = strength[0];
    model.normal_strength_max = strength[1];
    model.shear_strength_min = strength[2];
    model.shear_strength_max = strength[3];
  }
  model.breakage_energy = ScalarField("pdimpact::lamina_breakage_energy", n);
  model.theta = ScalarField("pdimpact::lamina_theta", n);
  model.dilatation_term = ScalarField("pdimpact::lamina_dilatation_term", n);
  model.has_rate = any_rank(std::any_of(tau.begin(), tau.end(), [](double t) { return t > 0; }));
  model.has_interply = any_rank(
      std::any_of(family.begin(), family.end(), [](Flag f) { return f == kInterplyBond; }));
  model.layer = Kokkos::View<double* [20], Kokkos::LayoutRight, MemSpace>("pdimpact::layer", n);
  model.frame_stress =
      Kokkos::View<double* [6], Kokkos::LayoutRight, MemSpace>("pdimpact::frame_stress", n);
  model.frame_before =
      Kokkos::View<double* [8], Kokkos::LayoutRight, MemSpace>("pdimpact::frame_before", n);
  std::vector<std::int64_t> slot(n + 1, 0);
  for (int i = 0; i < n; ++i) slot[i + 1] = slot[i] + new_offsets[i + 1] - interply_begin[i];
  model.interply_slot = to_device(slot, "pdimpact::lamina_interply_slot");
  // Pair ids in the order their first copy comes (on the whole model: the lower node's, as
  // rows go in global order); both copies of a pair held here share it. Each pair's toughness
  // G A from its lower node's lamina and spacing.
  const auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.global_id);
  std::vector<int> pair(slot[n], -1);
  std::vector<double> toughness;                    // per pair: G_Ic A, G_IIc A
  std::vector<Flag> across;                         // per pair: bonds two regions
  std::map<std::pair<int, int>, int> pair_of_ends;  // (lower, upper global id) -> pair
  for (int i = 0; i < n; ++i) {
    for (auto b = interply_begin[i]; b < new_offsets[i + 1]; ++b) {
      const int j = new_neighbors[b];
      const bool i_lower = id(i) < id(j);
      const auto ends = i_lower ? std::make_pair(id(i), id(j)) : std::make_pair(id(j), id(i));
      const auto [it, added] = pair_of_ends.emplace(ends, static_cast<int>(pair_of_ends.size()));
      if (added) {
        const int lower = i_lower ? i : j;
        const Region& g = regions[region(lower)];
        const double area = g.spacing[0] * g.spacing[0];
        toughness.push_back(laminae[g.material].mode_I_toughness * area);
        toughness.push_back(laminae[g.material].mode_II_toughness * area);
        across.push_back(region(i) != region(j));
      }
      pair[slot[i] + b - interply_begin[i]] = it->second;
    }
  }
  const int pairs = static_cast<int>(pair_of_ends.size());
  model.interply_pair = to_device(pair, "pdimpact::lamina_interply_pair");
  model.interply_reference = VectorField("pdimpact::lamina_interply_reference", pairs);
  model.interply_toughness = PlaneField("pdimpact::lamina_interply_toughness", pairs);
  {
    auto host = Kokkos::create_mirror_view(model.interply_toughness);
    for (int q = 0; q < pairs; ++q) {
      host(q, 0) = toughness[2 * q];
      host(q, 1) = toughness[2 * q + 1];
    }
    Kokkos::deep_copy(model.interply_toughness, host);
  }
  model.pair_result = Kokkos::View<double* [11], Kokkos::LayoutRight, MemSpace>(
      "pdimpact::lamina_pair_result", pairs);
  model.pair_broken = FlagField("pdimpact::lamina_pair_broken", pairs);
  model.pair_bondline = to_device(across, "pdimpact::lamina_pair_bondline");
  model.owned = nodes.owned;
  model.global_id = nodes.global_id;
  set_in_layer_groups(model);
  return model;
}

void set_in_layer_groups(LaminaModel& model) {
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.offsets);
  const auto begin = Kokkos::create_mirror_view_and_copy(HostSpace(), model.interply_begin);
  const auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.neighbors);
  const int n = static_cast<int>(begin.extent(0));
  std::vector<std::int64_t> group_offsets(n + 1, 0), first;
  for (int i = 0; i < n; ++i) {
    for (auto b = offsets(i); b < begin(i); ++b) {
      const bool same = b > offsets(i) && neighbors(b) == neighbors(b - 1) && first.back() == b - 1;
      if (!same) first.push_back(b);
    }
    group_offsets[i + 1] = static_cast<std::int64_t>(first.size());
  }
  first.push_back(offsets(n));
  model.group_offsets = to_device(group_offsets, "pdimpact::lamina_group_offsets");
  model.group_bond = to_device(first, "pdimpact::lamina_group_bond");
}

}  // namespace pdimpact
