#include "pdimpact/driver/ballistic_limit.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>

#include "pdimpact/core/error.hpp"
#include "pdimpact/driver/deck_schema.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

input::SchemaPtr ballistic_limit_schema() {
  using namespace input;
  using units::kVelocity;
  auto s = std::make_shared<Schema>(
      "`pdimpact v50`: shots at impactor speeds that bracket the ballistic limit.");
  s->quantity("Lower Velocity", kVelocity, "A speed that should not perforate", "", positive())
      .quantity("Upper Velocity", kVelocity, "A speed that should perforate", "", positive())
      .quantity("Tolerance", kVelocity, "Bisection stops when the bracket is narrower", "1 m/s",
                positive())
      .integer("Max Shots", "Upper bound on the number of shots", "12", at_least(2))
      .text("Velocities",
            "Instead of bisection: shoot these speeds, e.g. '300 350 400 ft/s' (one unit last)",
            "");
  return s;
}

namespace {

constexpr double kFoot = 0.3048;

std::vector<double> listed_velocities(const input::Section& s) {
  std::istringstream in(s.text("Velocities"));
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.size() < 2) return {};
  try {
    return units::parse(s.text("Velocities"), units::kVelocity, static_cast<int>(words.size()) - 1);
  } catch (const std::exception& e) {
    s.fail("Velocities", e.what());
  }
}

void write_table(const BallisticLimit& r, const std::string& path) {
  std::ostringstream t;
  t.precision(10);
  t << "shot,impact_velocity_m_s,impact_velocity_ft_s,residual_velocity_m_s,outcome,"
       "absorbed_energy_J,peak_force_N,wall_time_s,directory\n";
  for (std::size_t k = 0; k < r.shots.size(); ++k) {
    const Shot& s = r.shots[k];
    t << k + 1 << "," << s.impact_velocity << "," << s.impact_velocity / kFoot << ","
      << s.residual_velocity << "," << to_string(s.outcome) << "," << s.absorbed_energy << ","
      << s.peak_force << "," << s.wall_seconds << "," << s.directory << "\n";
  }
  if (comm::root()) output::write_text_atomically(path, t.str());
}

void update_bracket(BallisticLimit& r) {
  r.highest_stopped = 0;
  r.lowest_perforated = 0;
  for (const Shot& s : r.shots) {
    if (s.outcome == Outcome::Perforation) {
      if (r.lowest_perforated == 0 || s.impact_velocity < r.lowest_perforated) {
        r.lowest_perforated = s.impact_velocity;
      }
    } else if (s.impact_velocity > r.highest_stopped) {
      r.highest_stopped = s.impact_velocity;
    }
  }
  r.bracketed = r.highest_stopped > 0 && r.lowest_perforated > r.highest_stopped;
  r.v50 = r.bracketed ? 0.5 * (r.highest_stopped + r.lowest_perforated) : 0;
}

}  // namespace

void fit_lambert_jonas(BallisticLimit& r) {
  std::vector<const Shot*> perforating;
  for (const Shot& s : r.shots) {
    if (s.outcome == Outcome::Perforation) perforating.push_back(&s);
  }
  r.fitted = false;
  if (perforating.empty()) return;
  const double lo = r.highest_stopped, hi = r.lowest_perforated;
  double best = 1e300;
  for (int k = 0; k <= 2000; ++k) {
    const double vbl = lo + (hi - lo) * k / 2000.0;
    double num = 0, den = 0;
    for (const Shot* s : perforating) {
      const double g =
          std::sqrt(std::max(0.0, s->impact_velocity * s->impact_velocity - vbl * vbl));
      num += s->residual_velocity * g;
      den += g * g;
    }
    if (!(den > 0)) continue;
    const double a = num / den;
    double sse = 0;
    for (const Shot* s : perforating) {
      const double g =
          std::sqrt(std::max(0.0, s->impact_velocity * s->impact_velocity - vbl * vbl));
      sse += (s->residual_velocity - a * g) * (s->residual_velocity - a * g);
    }
    if (sse < best) {
      best = sse;
      r.fit_a = a;
      r.fit_vbl = vbl;
      r.fitted = true;
    }
  }
}

/// The shots of an earlier series' shots.csv (empty when there is none), read on rank 0 and
/// shared with the others (collective).
std::vector<Shot> read_table(const std::string& path) {
  std::vector<Shot> shots;
  std::string text;
  if (comm::root()) {
    std::ifstream file(path);
    text.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  std::istringstream in(comm::broadcast(text, 0));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cell;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cell.push_back(c);
    if (cell.size() != 9) throw RunError(path + ": a row without the 9 columns of a shots table");
    Shot s;
    s.impact_velocity = std::stod(cell[1]);
    s.residual_velocity = std::stod(cell[3]);
    for (Outcome o : {Outcome::Perforation, Outcome::Rebound, Outcome::Embedded}) {
      if (cell[4] == to_string(o)) s.outcome = o;
    }
    s.absorbed_energy = std::stod(cell[5]);
    s.peak_force = std::stod(cell[6]);
    s.wall_seconds = std::stod(cell[7]);
    s.directory = cell[8];
    shots.push_back(s);
  }
  return shots;
}

BallisticLimit run_ballistic_limit(const input::Deck& deck, const std::string& directory,
                                   std::ostream& log, bool resume) {
  const input::Section root = deck.root();
  if (!root.has_sublist("Impactor")) root.fail("Impactor", "pdimpact v50 needs an impactor");
  if (!root.has_sublist("Ballistic Limit")) {
    root.fail("Ballistic Limit", "pdimpact v50 needs a Ballistic Limit sublist (velocities)");
  }
  const input::Section settings = root.sublist("Ballistic Limit");
  const auto v0 = root.sublist("Impactor").vector3("Velocity", units::kVelocity);
  const double speed0 = std::sqrt(v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]);
  if (!(speed0 > 0))
    root.sublist("Impactor").fail("Velocity", "must be non-zero: it sets the direction");

  if (comm::root()) output::make_directory(directory);
  const std::vector<Shot> earlier =
      resume ? read_table(directory + "/shots.csv") : std::vector<Shot>();
  BallisticLimit r;
  auto shoot = [&](double speed) {
    char name[64], velocity[160];
    std::snprintf(name, sizeof name, "shot_%02zu", r.shots.size() + 1);
    const std::size_t k = r.shots.size();
    if (k < earlier.size() && earlier[k].directory == name &&
        std::fabs(earlier[k].impact_velocity - speed) <= 1e-9 * speed &&
        earlier[k].outcome != Outcome::Undecided) {
      r.shots.push_back(earlier[k]);
      update_bracket(r);
      log << "== " << name << ": " << speed << " m/s (" << speed / kFoot
          << " ft/s), from shots.csv: " << to_string(earlier[k].outcome) << std::endl;
      return earlier[k].outcome == Outcome::Perforation;
    }
    std::snprintf(velocity, sizeof velocity, "%.17g %.17g %.17g m/s", v0[0] / speed0 * speed,
                  v0[1] / speed0 * speed, v0[2] / speed0 * speed);
    log << "== " << name << ": " << speed << " m/s (" << speed / kFoot << " ft/s)" << std::endl;
    Simulation sim(deck.with_value("Impactor/Velocity", velocity, *deck_schema()));
    Shot shot;
    shot.directory = std::string(name);
    sim.set_output_directory(directory + "/" + name);
    const RunSummary s = sim.run(log);
    shot.impact_velocity = s.impact_velocity;
    shot.residual_velocity = s.residual_velocity;
    shot.outcome = s.outcome;
    shot.absorbed_energy = s.absorbed_energy;
    shot.peak_force = s.peak_force;
    shot.wall_seconds = s.wall_seconds;
    r.shots.push_back(shot);
    update_bracket(r);
    write_table(r, directory + "/shots.csv");
    log << "   " << to_string(shot.outcome) << ", residual velocity " << shot.residual_velocity
        << " m/s" << std::endl;
    return shot.outcome == Outcome::Perforation;
  };

  const auto listed = listed_velocities(settings);
  if (!listed.empty()) {
    for (double v : listed) shoot(v);
  } else {
    if (!settings.has("Lower Velocity") || !settings.has("Upper Velocity")) {
      settings.fail("Lower Velocity", "give Lower and Upper Velocity, or Velocities");
    }
    double lo = settings.quantity("Lower Velocity", units::kVelocity);
    double hi = settings.quantity("Upper Velocity", units::kVelocity);
    if (!(hi > lo)) settings.fail("Upper Velocity", "must exceed Lower Velocity");
    const double tolerance = settings.quantity("Tolerance", units::kVelocity);
    const int max_shots = settings.integer("Max Shots");
    if (shoot(lo)) throw RunError("the Lower Velocity perforated: lower it and run again");
    if (!shoot(hi)) throw RunError("the Upper Velocity did not perforate: raise it and run again");
    while (hi - lo > tolerance && static_cast<int>(r.shots.size()) < max_shots) {
      const double mid = 0.5 * (lo + hi);
      (shoot(mid) ? hi : lo) = mid;
    }
  }
  fit_lambert_jonas(r);

  std::ostringstream t;
  t.precision(8);
  t << "shots: " << r.shots.size() << "\n"
    << "bracketed: " << (r.bracketed ? "yes" : "no") << "\n"
    << "highest_non_perforating_m_s: " << r.highest_stopped << "\n"
    << "lowest_perforating_m_s: " << r.lowest_perforated << "\n"
    << "v50_m_s: " << r.v50 << "\n"
    << "v50_ft_s: " << r.v50 / kFoot << "\n"
    << "lambert_jonas_a: " << r.fit_a << "\n"
    << "lambert_jonas_p: " << r.fit_p << "\n"
    << "lambert_jonas_vbl_m_s: " << r.fit_vbl << "\n";
  if (comm::root()) output::write_text_atomically(directory + "/v50.txt", t.str());
  log << "V50 = " << r.v50 << " m/s (" << r.v50 / kFoot << " ft/s), bracket [" << r.highest_stopped
      << ", " << r.lowest_perforated << "] m/s; table in " << directory << "/shots.csv"
      << std::endl;
  return r;
}

}  // namespace pdimpact
