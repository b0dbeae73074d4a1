#include "pdimpact/material/laminate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pdimpact::laminate {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Angles equal to round-off (layups written in degrees) are one angle.
long angle_key(double angle) {
  return std::lround(angle * 180.0 / kPi * 1e6);
}

}  // namespace

Matrix3 reduced_stiffness(const LaminaElastic& l) {
  const double nu21 = l.nu12 * l.E22 / l.E11;
  const double d = 1.0 - l.nu12 * nu21;
  Matrix3 q{};
  q[0][0] = l.E11 / d;
  q[1][1] = l.E22 / d;
  q[0][1] = q[1][0] = l.nu12 * l.E22 / d;
  q[2][2] = l.G12;
  return q;
}

Matrix3 rotated_stiffness(const Matrix3& q, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double c2 = c * c, s2 = s * s, cs = c * s;
  const double q11 = q[0][0], q22 = q[1][1], q12 = q[0][1], q66 = q[2][2];
  Matrix3 r{};
  r[0][0] = q11 * c2 * c2 + 2 * (q12 + 2 * q66) * s2 * c2 + q22 * s2 * s2;
  r[1][1] = q11 * s2 * s2 + 2 * (q12 + 2 * q66) * s2 * c2 + q22 * c2 * c2;
  r[0][1] = r[1][0] = (q11 + q22 - 4 * q66) * s2 * c2 + q12 * (s2 * s2 + c2 * c2);
  r[2][2] = (q11 + q22 - 2 * q12 - 2 * q66) * s2 * c2 + q66 * (s2 * s2 + c2 * c2);
  r[0][2] = r[2][0] = (q11 - q12 - 2 * q66) * c2 * cs + (q12 - q22 + 2 * q66) * s2 * cs;
  r[1][2] = r[2][1] = (q11 - q12 - 2 * q66) * s2 * cs + (q12 - q22 + 2 * q66) * c2 * cs;
  return r;
}

std::vector<Ply> parse_layup(const std::string& text, double ply_thickness) {
  const auto open = text.find('['), close = text.find(']');
  if (open != 0 || close == std::string::npos) {
    throw std::invalid_argument("layup '" + text + "' must look like [45/0/-45/90]3s");
  }
  std::vector<double> angles;
  std::string body = text.substr(1, close - 1);
  std::stringstream in(body);
  for (std::string item; std::getline(in, item, '/');) {
    bool pair = false;
    for (const std::string prefix : {"+-", "\u00b1"}) {
      if (item.rfind(prefix, 0) == 0) {
        item = item.substr(prefix.size());
        pair = true;
      }
    }
    char* end = nullptr;
    const double degrees = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(degrees)) {
      throw std::invalid_argument("layup '" + text + "': '" + item +
                                  "' is not an angle in degrees");
    }
    angles.push_back(degrees * kPi / 180.0);
    if (pair) angles.push_back(-degrees * kPi / 180.0);
  }
  if (angles.empty()) throw std::invalid_argument("layup '" + text + "' has no ply");
  std::string suffix = text.substr(close + 1);
  const bool symmetric = !suffix.empty() && suffix.back() == 's';
  if (symmetric) suffix.pop_back();
  long repeats = 1;
  if (!suffix.empty()) {
    char* end = nullptr;
    repeats = std::strtol(suffix.c_str(), &end, 10);
    if (*end != '\0' || repeats < 1) {
      throw std::invalid_argument("layup '" + text + "': '" + suffix +
                                  "' after ']' must be a repeat count and/or 's'");
    }
  }
  // Far above any laminate (the paper's skin has 24 plies): a typo, not a layup.
  constexpr long kMostPlies = 10000;
  if (repeats * static_cast<long>(angles.size()) * (symmetric ? 2 : 1) > kMostPlies) {
    throw std::invalid_argument("layup '" + text + "' has more than " + std::to_string(kMostPlies) +
                                " plies");
  }
  std::vector<double> stack;
  for (int r = 0; r < repeats; ++r) stack.insert(stack.end(), angles.begin(), angles.end());
  if (symmetric) stack.insert(stack.end(), stack.rbegin(), stack.rend());
  std::vector<Ply> plies;
  for (double a : stack) plies.push_back({a, ply_thickness});
  return plies;
}

Stiffness laminate_stiffness(const std::vector<Ply>& plies, const LaminaElastic& lamina) {
  Stiffness s;
  for (const auto& p : plies) s.thickness += p.thickness;
  const Matrix3 q = reduced_stiffness(lamina);
  double top = 0.5 * s.thickness;
  for (const auto& p : plies) {
    const double bottom = top - p.thickness;
    const Matrix3 qb = rotated_stiffness(q, p.angle);
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        s.A[a][b] += qb[a][b] * (top - bottom);
        s.B[a][b] += qb[a][b] * (top * top - bottom * bottom) / 2.0;
        s.D[a][b] += qb[a][b] * (top * top * top - bottom * bottom * bottom) / 3.0;
      }
    }
    top = bottom;
  }
  return s;
}

Matrix3 invert(const Matrix3& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Matrix3 r{};
  r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  return r;
}

InPlaneConstants in_plane_constants(const Stiffness& s) {
  const Matrix3 a = invert(s.A);  // in-plane compliance times 1/h
  InPlaneConstants c;
  c.Ex = 1.0 / (s.thickness * a[0][0]);
  c.Ey = 1.0 / (s.thickness * a[1][1]);
  c.Gxy = 1.0 / (s.thickness * a[2][2]);
  c.nuxy = -a[0][1] / a[0][0];
  return c;
}

std::vector<Ply> smear(const std::vector<Ply>& plies, int count) {
  // Plies of each angle, in stacking order, with their mid-depths.
  std::map<long, std::vector<std::size_t>> by_angle;
  std::vector<double> depth(plies.size());
  double total = 0, top = 0;
  for (std::size_t k = 0; k < plies.size(); ++k) {
    by_angle[angle_key(plies[k].angle)].push_back(k);
    depth[k] = top + 0.5 * plies[k].thickness;
    top += plies[k].thickness;
  }
  total = top;
  if (count > static_cast<int>(plies.size())) {
    throw std::invalid_argument(
        "the layup has " + std::to_string(plies.size()) + " plies, so " + std::to_string(count) +
        " sublaminates cannot each hold one (at most " + std::to_string(plies.size()) + ")");
  }
  if (count < static_cast<int>(by_angle.size())) {
    throw std::invalid_argument(std::to_string(count) + " sublaminates cannot hold the " +
                                std::to_string(by_angle.size()) + " ply angles of the layup");
  }
  // Sublaminates per angle: one each, the rest by largest remainder of the thickness share.
  struct Share {
    long key;
    double thickness;
    int groups;
    double remainder;
  };
  std::vector<Share> shares;
  for (const auto& [key, members] : by_angle) {
    double t = 0;
    for (auto k : members) t += plies[k].thickness;
    shares.push_back({key, t, 1, 0});
  }
  int left = count - static_cast<int>(shares.size());
  for (auto& s : shares) {
    const double ideal = count * s.thickness / total;
    const int extra = std::max(0, std::min(left, static_cast<int>(std::floor(ideal)) - 1));
    s.groups += extra;
    left -= extra;
    s.remainder = ideal - s.groups;
  }
  while (left > 0) {
    auto best = std::max_element(shares.begin(), shares.end(), [](const Share& a, const Share& b) {
      return a.remainder < b.remainder;
    });
    best->groups += 1;
    best->remainder -= 1;
    --left;
  }
  // Split each angle's plies, in order, into its groups (ply counts as equal as possible).
  struct Group {
    double angle, thickness, depth;
  };
  std::vector<Group> groups;
  for (const auto& s : shares) {
    const auto& members = by_angle[s.key];
    const std::size_t n = members.size();
    if (static_cast<std::size_t>(s.groups) > n) {
      throw std::invalid_argument(
          "the layup's " + std::to_string(n) + " plies at " +
          std::to_string(std::lround(plies[members.front()].angle * 180 / kPi)) +
          " deg would be split into " + std::to_string(s.groups) + " of its " +
          std::to_string(count) +
          " sublaminates (by thickness share): fewer sublaminates, "
          "please");
    }
    std::size_t first = 0;
    for (int g = 0; g < s.groups; ++g) {
      const std::size_t last = (g + 1) * n / s.groups;
      Group group{plies[members[first]].angle, 0, 0};
      for (std::size_t m = first; m < last; ++m) {
        group.thickness += plies[members[m]].thickness;
        group.depth += plies[members[m]].thickness * depth[members[m]];
      }
      group.depth /= group.thickness;
      groups.push_back(group);
      first = last;
    }
  }
  std::stable_sort(groups.begin(), groups.end(),
                   [](const Group& a, const Group& b) { return a.depth < b.depth; });
  std::vector<Ply> out;
  for (const auto& g : groups) out.push_back({g.angle, g.thickness});
  return out;
}

std::vector<AngleShare> angle_shares(const std::vector<Ply>& plies) {
  std::vector<AngleShare> shares;
  std::vector<long> keys;
  double total = 0;
  for (const auto& p : plies) total += p.thickness;
  for (const auto& p : plies) {
    const long key = angle_key(p.angle);
    const auto at = std::find(keys.begin(), keys.end(), key);
    if (at == keys.end()) {
      keys.push_back(key);
      shares.push_back({p.angle, p.thickness / total});
    } else {
      shares[at - keys.begin()].fraction += p.thickness / total;
    }
  }
  return shares;
}

std::vector<Ply> smear_homogeneous(const std::vector<Ply>& plies, int count) {
  if (count < 1) throw std::invalid_argument("at least one sublaminate is needed");
  double total = 0;
  for (const auto& p : plies) total += p.thickness;
  return std::vector<Ply>(count, Ply{0.0, total / count});
}

Stiffness homogeneous_stiffness(const Stiffness& plies) {
  Stiffness s;
  s.thickness = plies.thickness;
  s.A = plies.A;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) s.D[a][b] = plies.A[a][b] * s.thickness * s.thickness / 12;
  return s;
}

double relative_difference(const Matrix3& a, const Matrix3& b) {
  double diff = 0, scale = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      diff = std::max(diff, std::fabs(a[i][j] - b[i][j]));
      scale = std::max(scale, std::fabs(b[i][j]));
    }
  }
  return scale > 0 ? diff / scale : diff;
}

}  // namespace pdimpact::laminate
