#include "pdimpact/driver/ballistic_limit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>

#include "pdimpact/core/error.hpp"
#include "pdimpact/core/random.hpp"
#include "pdimpact/core/version.hpp"
#include "pdimpact/driver/deck_schema.hpp"
#include "pdimpact/driver/shot_table.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/input/deck_fingerprint.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

namespace {
constexpr double kFoot = 0.3048;
constexpr double kPi = 3.14159265358979323846;
constexpr std::uint64_t kSeedStream = 5, kPerturbationStream = 6;
}  // namespace

input::SchemaPtr ballistic_limit_schema() {
  using namespace input;
  using units::kVelocity;
  auto s = std::make_shared<Schema>(
      "`pdimpact v50`: shots that bracket the ballistic limit, then an optional ensemble of "
      "perturbed shots around it for a probit V50 with its 95 % interval.");
  s->quantity("Lower Velocity", kVelocity, "A speed that should not perforate", "", positive())
      .quantity("Upper Velocity", kVelocity, "A speed that should perforate", "", positive())
      .quantity("Tolerance", kVelocity, "Bisection stops when the bracket is narrower", "1 m/s",
                positive())
      .integer("Max Shots", "Upper bound on the number of bisection shots", "12", at_least(2))
      .text("Velocities",
            "Instead of bisection: shoot these speeds, e.g. '300 350 400 ft/s' (one unit last)", "")
      .integer("Ensemble Shots",
               "After the bisection (or the listed speeds): this many perturbed shots at speeds "
               "spread evenly over V50 +- Ensemble Spread (V50 the middle of the bracket)",
               "0", at_least(0))
      .text("Added Velocities",
            "After the ensemble: perturbed shots (each its own seed, as the ensemble's) at these "
            "speeds, e.g. '350 355 ft/s' (one unit last): where the ensemble came out off V50, "
            "add them and run again with --resume; the earlier shots are kept",
            "")
      .quantity("Ensemble Spread", kVelocity,
                "Half the range of the ensemble's speeds; by default 2 x Tolerance", "", positive())
      .integer("Seed",
               "Seed of the ensemble's perturbations: shot n draws its own from (Seed, n), so "
               "the seed and the deck reproduce every shot bitwise",
               "1", at_least(0))
      .quantity("Impact Point Scatter", units::kLength,
                "Ensemble shots: the impact point moves across the flight direction to a point "
                "uniform in a disc of this radius",
                "0 m", non_negative())
      .quantity("Obliquity Scatter", units::kDimensionless,
                "Ensemble shots: the flight direction tilts from the nominal one by an angle "
                "uniform over the cone of this half-angle, e.g. '2 deg' (at most 30 deg)",
                "0 deg", between(0.0, kPi / 6))
      .integer("MIL-STD Pairs",
               "MIL-STD-662F style V50: the mean of this many highest partial and as many "
               "lowest complete penetrations",
               "3", at_least(1))
      .quantity("MIL-STD Spread", kVelocity,
                "The MIL-STD-662F style V50 needs those speeds to lie within this spread",
                "125 ft/s", positive());
  return s;
}

namespace {

/// The speeds of a list parameter (Velocities, Added Velocities): numbers and one unit.
std::vector<double> listed_velocities(const input::Section& s,
                                      const std::string& name = "Velocities") {
  std::istringstream in(s.text(name));
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty()) return {};
  if (words.size() < 2) s.fail(name, "expected speeds and one unit, e.g. '300 350 ft/s'");
  std::vector<double> speeds;
  try {
    speeds = units::parse(s.text(name), units::kVelocity, static_cast<int>(words.size()) - 1);
  } catch (const std::exception& e) {
    s.fail(name, e.what());
  }
  for (double v : speeds) {
    if (!(v > 0)) s.fail(name, "expected positive speeds");
  }
  return speeds;
}

/// What a series that did not bracket V50 needs next, from the speeds it shot (m/s and ft/s).
std::string bracket_advice(const BallisticLimit& r) {
  const auto speed = [](double v) {
    std::ostringstream text;
    text << v << " m/s (" << v / kFoot << " ft/s)";
    return text.str();
  };
  if (r.lowest_perforated == 0 && r.highest_stopped == 0) {
    return "no shot counted (see the warnings): add speeds that decide";
  }
  if (r.lowest_perforated == 0) {
    return "none perforated: add a speed above " + speed(r.highest_stopped);
  }
  if (r.highest_stopped == 0) {
    return "all perforated: add a speed below " + speed(r.lowest_perforated);
  }
  return "a stop at " + speed(r.highest_stopped) + " lies above a perforation at " +
         speed(r.lowest_perforated) + ": add speeds around them";
}

}  // namespace

void check_ballistic_limit_settings(const input::Section& settings) {
  listed_velocities(settings, "Added Velocities");
  if (!listed_velocities(settings).empty()) return;
  if (!settings.has("Lower Velocity") || !settings.has("Upper Velocity")) {
    settings.fail("Lower Velocity", "give Lower and Upper Velocity, or Velocities");
  }
  if (!(settings.quantity("Upper Velocity", units::kVelocity) >
        settings.quantity("Lower Velocity", units::kVelocity))) {
    settings.fail("Upper Velocity", "must exceed Lower Velocity");
  }
}

namespace {

void update_bracket(BallisticLimit& r) {
  r.highest_stopped = 0;
  r.lowest_perforated = 0;
  for (const Shot& s : r.shots) {
    if (s.outcome == Outcome::Perforation) {
      if (r.lowest_perforated == 0 || s.impact_velocity < r.lowest_perforated) {
        r.lowest_perforated = s.impact_velocity;
      }
    } else if (counts_for_ballistic_limit(s.outcome) && s.impact_velocity > r.highest_stopped) {
      r.highest_stopped = s.impact_velocity;
    }
  }
  r.bracketed = r.highest_stopped > 0 && r.lowest_perforated > r.highest_stopped;
  r.bracket_v50 = r.bracketed ? 0.5 * (r.highest_stopped + r.lowest_perforated) : 0;
}

/// The text of the file at `path` on rank 0, on every rank (empty when there is none).
std::string read_on_root(const std::string& path) {
  std::string text;
  if (comm::root()) {
    std::ifstream file(path);
    text.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  return comm::broadcast(text, 0);
}

/// The shots of the table at `path` (read on rank 0), on every rank: every rank parses the
/// same text, so that all of them fail alike on a bad table.
std::vector<Shot> shared_shot_table(const std::string& path) {
  return parse_shot_table(read_on_root(path), path);
}

std::string vector_text(const std::array<double, 3>& v, const char* unit) {
  char text[200];
  std::snprintf(text, sizeof text, "%.17g %.17g %.17g %s", v[0], v[1], v[2], unit);
  return text;
}

/// Unit vectors e1, e2 across the unit direction w.
void across(const std::array<double, 3>& w, std::array<double, 3>& e1, std::array<double, 3>& e2) {
  // Start from the coordinate axis least aligned with w.
  int k = 0;
  for (int d = 1; d < 3; ++d) {
    if (std::fabs(w[d]) < std::fabs(w[k])) k = d;
  }
  std::array<double, 3> a{0, 0, 0};
  a[k] = 1;
  e1 = {w[1] * a[2] - w[2] * a[1], w[2] * a[0] - w[0] * a[2], w[0] * a[1] - w[1] * a[0]};
  const double n = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& c : e1) c /= n;
  e2 = {w[1] * e1[2] - w[2] * e1[1], w[2] * e1[0] - w[0] * e1[2], w[0] * e1[1] - w[1] * e1[0]};
}

/// Thrown by a report's bisection at its first unfinished shot.
struct BisectionStopped {};

/// One shot's deck: the impactor at `speed` along the nominal direction, or, for an ensemble
/// shot (seed > 0), with the impact point and direction it draws and its own strength seed.
struct ShotSetup {
  const input::Deck& deck;
  std::array<double, 3> position, direction;  // nominal
  double point_scatter, obliquity_scatter;

  input::Deck deck_for(Shot& shot) const {
    std::array<double, 3> p = position, w = direction;
    if (shot.seed > 0) {
      const auto seed = static_cast<std::uint64_t>(shot.seed);
      auto u = [&](int k) { return random::uniform(seed, kPerturbationStream, k); };
      std::array<double, 3> e1, e2;
      across(direction, e1, e2);
      const double r = point_scatter * std::sqrt(u(0)), phi = 2 * kPi * u(1);
      const double cos_theta = 1 - u(2) * (1 - std::cos(obliquity_scatter));
      const double sin_theta = std::sqrt(std::max(0.0, 1 - cos_theta * cos_theta));
      const double psi = 2 * kPi * u(3);
      for (int d = 0; d < 3; ++d) {
        p[d] += r * (std::cos(phi) * e1[d] + std::sin(phi) * e2[d]);
        w[d] =
            cos_theta * direction[d] + sin_theta * (std::cos(psi) * e1[d] + std::sin(psi) * e2[d]);
      }
      shot.impact_offset = r;
      shot.obliquity = std::acos(std::min(1.0, cos_theta));
    }
    std::array<double, 3> v;
    for (int d = 0; d < 3; ++d) v[d] = w[d] * shot.impact_velocity;
    const input::SchemaPtr schema = deck_schema();
    input::Deck d = deck.with_value("Impactor/Velocity", vector_text(v, "m/s"), *schema);
    if (shot.seed == 0) return d;
    d = d.with_value("Impactor/Position", vector_text(p, "m"), *schema);
    if (deck.root().has_sublist("Strength Scatter")) {
      d = d.with_integer("Strength Scatter/Seed", static_cast<int>(shot.seed), *schema);
    }
    return d;
  }
};

/// A shot a kill cut off leaves its directory with a checkpoint (Output/Checkpoint Interval)
/// and no row in the series' tables. On --resume the directory moves aside to
/// <dir>.interrupted and the shot continues from that checkpoint into <dir>, carrying the
/// earlier history rows and snapshots (Simulation::restore_checkpoint); where the continued run
/// was killed too, its own (newer) checkpoint is the one, and the older copy goes. Returns the
/// checkpoint to continue from, "" where there is none. Collective over the current ranks.
std::string interrupted_checkpoint(const std::string& dir) {
  namespace fs = std::filesystem;
  const std::string aside = dir + ".interrupted";
  std::string found;
  if (comm::root()) {
    std::error_code ec;
    if (fs::exists(dir + "/checkpoint.h5", ec)) {
      fs::remove_all(aside, ec);
      fs::rename(dir, aside, ec);
      if (ec) throw RunError("cannot move " + dir + " aside to " + aside + ": " + ec.message());
    }
    if (fs::exists(aside + "/checkpoint.h5", ec)) found = aside + "/checkpoint.h5";
  }
  return comm::broadcast(found, 0);
}

/// Runs `shot` (its speed and seed set) into `directory`/`shot.directory`, on the ranks of the
/// current communicator; with `resume`, a shot a kill cut off goes on from its checkpoint.
void run_shot(const ShotSetup& setup, Shot& shot, const std::string& directory, std::ostream& log,
              bool resume) {
  const std::string dir = directory + "/" + shot.directory;
  const std::string checkpoint = resume ? interrupted_checkpoint(dir) : "";
  std::optional<Simulation> sim;
  auto fresh = [&] {
    sim.emplace(setup.deck_for(shot));
    sim->set_output_directory(dir);
  };
  fresh();
  if (!checkpoint.empty()) {
    try {  // every rank reads the same attributes, so all refuse alike
      sim->restore_checkpoint(checkpoint);
      log << "   continuing from " << checkpoint << " (step " << sim->step_count() << ")"
          << std::endl;
    } catch (const RunError& e) {  // another shot's (the series' speeds changed), or unreadable
      log << "warning: " << e.what() << "; " << shot.directory << " runs from t = 0" << std::endl;
      fresh();
    }
  }
  const RunSummary s = sim->run(log);
  if (!checkpoint.empty() && comm::root()) {
    std::error_code ec;
    std::filesystem::remove_all(dir + ".interrupted", ec);
  }
  shot.residual_velocity = s.residual_velocity;
  shot.outcome = s.outcome;
  shot.absorbed_energy = s.absorbed_energy;
  shot.peak_force = s.peak_force;
  shot.wall_seconds = s.wall_seconds;
}

bool same_shot(const Shot& a, const Shot& b) {
  return a.directory == b.directory && a.seed == b.seed &&
         std::fabs(a.impact_velocity - b.impact_velocity) <= 1e-9 * b.impact_velocity &&
         a.outcome != Outcome::Undecided;
}

std::string shot_name(std::size_t number) {
  char name[32];
  std::snprintf(name, sizeof name, "shot_%02zu", number);
  return name;
}

std::string interval_end(double v) {
  if (!std::isfinite(v)) return "unbounded";
  std::ostringstream os;
  os.precision(8);
  os << v;
  return os.str();
}

/// The speeds and outcomes (perforated or not) of the shots that count for the limit.
void counted_shots(const std::vector<Shot>& shots, std::vector<double>& v,
                   std::vector<bool>& perforated) {
  for (const Shot& s : shots) {
    if (!counts_for_ballistic_limit(s.outcome)) continue;
    v.push_back(s.impact_velocity);
    perforated.push_back(s.outcome == Outcome::Perforation);
  }
}

void write_probit_curve(const BallisticLimit& r, const std::string& path) {
  std::vector<double> v;
  std::vector<bool> perforated;
  counted_shots(r.shots, v, perforated);
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double margin = std::max(0.5 * (*hi - *lo), 3 * r.probit.sigma);
  const double from = std::max(0.0, *lo - margin), to = *hi + margin;
  std::vector<double> speeds;
  for (int k = 0; k <= 100; ++k) speeds.push_back(from + (to - from) * k / 100);
  const ProbitBand band = probit_band(v, perforated, r.probit, speeds);
  std::ostringstream t;
  t.precision(10);
  t << "speed_m_s,probability,low,high\n";
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    t << band.speed[k] << "," << band.probability[k] << "," << band.low[k] << "," << band.high[k]
      << "\n";
  }
  output::write_text_atomically(path, t.str());
}

void write_results(const BallisticLimit& r, const std::string& directory) {
  std::ostringstream t;
  t.precision(8);
  const ProbitFit& p = r.probit;
  const double v50 = p.fitted ? p.v50 : r.bracket_v50;
  int counted = 0;
  for (const Shot& s : r.shots) counted += counts_for_ballistic_limit(s.outcome);
  t << "code_version: " << version() << "\n"
    << "shots: " << r.shots.size() << "\n"
    << "counted_shots: " << counted << "\n"
    << "shots_not_run: " << r.not_run << "\n"
    << "bracketed: " << (r.bracketed ? "yes" : "no") << "\n"
    << "highest_non_perforating_m_s: " << r.highest_stopped << "\n"
    << "lowest_perforating_m_s: " << r.lowest_perforated << "\n"
    << "bracket_v50_m_s: " << r.bracket_v50 << "\n"
    << "v50_m_s: " << v50 << "\n"
    << "v50_ft_s: " << v50 / kFoot << "\n"
    << "probit: "
    << (!p.fitted     ? "not fitted (one kind of outcome)"
        : p.separated ? "separated (no overlap zone: sigma's estimate is 0)"
                      : "fitted")
    << "\n"
    << "v50_low_m_s: " << interval_end(p.fitted ? p.v50_low : 0) << "\n"
    << "v50_high_m_s: " << interval_end(p.fitted ? p.v50_high : 0) << "\n"
    << "sigma_m_s: " << p.sigma << "\n"
    << "sigma_low_m_s: " << p.sigma_low << "\n"
    << "sigma_high_m_s: " << interval_end(p.sigma_high) << "\n"
    << "v10_m_s: " << p.v10 << "\n"
    << "v90_m_s: " << p.v90 << "\n"
    << "mil_std_v50_m_s: "
    << (r.mil_std.determined ? interval_end(r.mil_std.v50) : "not determined") << "\n"
    << "mil_std_pairs: " << r.mil_std.pairs << "\n"
    << "mil_std_spread_m_s: " << r.mil_std.spread << "\n"
    << "lambert_jonas: "
    << (r.fitted ? "fitted" : "not determined (fewer than three perforating shots)") << "\n"
    << "lambert_jonas_a: " << r.fit_a << "\n"
    << "lambert_jonas_p: " << r.fit_p << "\n"
    << "lambert_jonas_vbl_m_s: " << r.fit_vbl << "\n";
  output::write_text_atomically(directory + "/v50.txt", t.str());
  if (p.fitted) write_probit_curve(r, directory + "/v50_probit.csv");
}

}  // namespace

void fit_lambert_jonas(BallisticLimit& r) {
  std::vector<const Shot*> perforating;
  for (const Shot& s : r.shots) {
    if (s.outcome == Outcome::Perforation) perforating.push_back(&s);
  }
  r.fitted = false;
  r.fit_a = r.fit_vbl = 0;
  if (perforating.size() < 3) return;  // two parameters: fewer points do not test the curve
  // v_bl below the slowest perforation: on a grid, then on a finer one around the best.
  double best = 1e300;
  auto search = [&](double lo, double hi) {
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
  };
  const double top = r.lowest_perforated, cell = top / 2000.0;
  search(0.0, top);
  if (r.fitted) search(std::max(0.0, r.fit_vbl - cell), std::min(top, r.fit_vbl + cell));
}

MilStdEstimate mil_std_estimate(const std::vector<Shot>& shots, int pairs, double spread) {
  std::vector<double> partial, complete;
  for (const Shot& s : shots) {
    if (s.outcome == Outcome::Perforation) complete.push_back(s.impact_velocity);
    if (s.outcome == Outcome::Rebound || s.outcome == Outcome::Embedded) {
      partial.push_back(s.impact_velocity);
    }
  }
  MilStdEstimate e;
  e.pairs = pairs;
  if (static_cast<int>(partial.size()) < pairs || static_cast<int>(complete.size()) < pairs) {
    return e;
  }
  std::sort(partial.begin(), partial.end(), std::greater<double>());
  std::sort(complete.begin(), complete.end());
  std::vector<double> used(partial.begin(), partial.begin() + pairs);
  used.insert(used.end(), complete.begin(), complete.begin() + pairs);
  const auto [lo, hi] = std::minmax_element(used.begin(), used.end());
  e.spread = *hi - *lo;
  double sum = 0;
  for (double v : used) sum += v;
  e.v50 = sum / used.size();
  e.determined = e.spread <= spread;
  return e;
}

namespace {

/// The series' deck in DIR/series.txt (its fingerprint, input/deck_fingerprint.hpp): written
/// when a series starts, compared when one resumes, so that a resumed series cannot mix shots of
/// two models (another fracture energy, layup or mesh).
void check_series_deck(const input::Deck& deck, const std::string& directory, bool resume,
                       std::ostream& log) {
  const std::string path = directory + "/series.txt";
  const std::string fingerprint = std::to_string(input::deck_fingerprint(deck.list()));
  std::string recorded;
  if (resume) {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("deck_fingerprint: ", 0) == 0) recorded = line.substr(18);
    }
    if (recorded.empty()) {
      log << "warning: " << path << " is missing, so the shots in " << directory
          << " cannot be checked to come from this deck" << std::endl;
    } else if (recorded != fingerprint) {
      throw InputError(deck.file(), "",
                       "the deck differs from the one the series in " + directory +
                           " was run with (" + path +
                           "), so its shots would not be of one "
                           "model: resume with that deck, or write this one elsewhere "
                           "(--output)");
    }
  }
  if (comm::root() && recorded.empty()) {
    output::write_text_atomically(path, "deck: " + deck.file() + "\ndeck_fingerprint: " +
                                            fingerprint + "\ncode_version: " + version() + "\n");
  }
}

}  // namespace

BallisticLimit run_ballistic_limit(const input::Deck& deck, const std::string& directory,
                                   std::ostream& log, SeriesStart start, int groups) {
  const bool resume = start != SeriesStart::Fresh, report = start == SeriesStart::Report;
  const input::Section root = deck.root();
  if (!root.has_sublist("Impactor")) root.fail("Impactor", "pdimpact v50 needs an impactor");
  if (!root.has_sublist("Ballistic Limit")) {
    root.fail("Ballistic Limit", "pdimpact v50 needs a Ballistic Limit sublist (velocities)");
  }
  const input::Section settings = root.sublist("Ballistic Limit");
  check_ballistic_limit_settings(settings);
  const input::Section impactor = root.sublist("Impactor");
  const auto v0 = impactor.vector3("Velocity", units::kVelocity);
  const double speed0 = std::sqrt(v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]);
  if (!(speed0 > 0)) impactor.fail("Velocity", "must be non-zero: it sets the direction");
  const int ensemble = settings.integer("Ensemble Shots");
  const std::vector<double> added = listed_velocities(settings, "Added Velocities");
  const int perturbed = ensemble + static_cast<int>(added.size());
  if (groups > 1 && perturbed == 0) {
    settings.fail("Ensemble Shots",
                  "--groups runs ensemble (and added) shots at once: give Ensemble Shots");
  }
  if (groups > comm::world_size()) {
    throw InputError("--groups " + std::to_string(groups) + " needs at least as many MPI ranks (" +
                     std::to_string(comm::world_size()) + " now)");
  }
  const ShotSetup setup{deck,
                        impactor.vector3("Position", units::kLength),
                        {v0[0] / speed0, v0[1] / speed0, v0[2] / speed0},
                        settings.quantity("Impact Point Scatter", units::kLength),
                        settings.quantity("Obliquity Scatter", units::kDimensionless)};

  const bool has_table = std::filesystem::exists(directory + "/shots.csv");
  if (report && comm::broadcast(has_table ? "yes" : "no", 0) == "no") {
    throw InputError(directory +
                     "/shots.csv is missing: --report needs the output directory of "
                     "a series that has finished at least one shot");
  }
  if (comm::root()) output::make_directory(directory);
  check_series_deck(deck, directory, resume, log);
  const std::vector<Shot> earlier =
      resume ? shared_shot_table(directory + "/shots.csv") : std::vector<Shot>();
  BallisticLimit r;
  auto write_table = [&] {
    if (comm::root()) output::write_text_atomically(directory + "/shots.csv", shot_table(r.shots));
  };
  auto earlier_shot = [&](const Shot& planned, Shot& found) {
    for (const Shot& e : earlier) {
      if (same_shot(e, planned)) {
        found = e;
        return true;
      }
    }
    return false;
  };

  // Nominal shots, one after the other on all ranks. A report stops at the first one not
  // finished: the bisection's later speeds depend on its outcome.
  bool stopped = false;
  auto shoot = [&](double speed) {
    Shot shot;
    shot.impact_velocity = speed;
    shot.directory = shot_name(r.shots.size() + 1);
    if (earlier_shot(shot, shot)) {
      log << "== " << shot.directory << ": " << speed << " m/s (" << speed / kFoot
          << " ft/s), from shots.csv: " << to_string(shot.outcome) << std::endl;
    } else if (report) {
      log << "== " << shot.directory << ": " << speed << " m/s (" << speed / kFoot
          << " ft/s), not run (--report)" << std::endl;
      stopped = true;
      return Outcome::Undecided;
    } else {
      log << "== " << shot.directory << ": " << speed << " m/s (" << speed / kFoot << " ft/s)"
          << std::endl;
      run_shot(setup, shot, directory, log, resume);
      log << "   " << to_string(shot.outcome) << ", residual velocity " << shot.residual_velocity
          << " m/s" << std::endl;
    }
    r.shots.push_back(shot);
    update_bracket(r);
    write_table();
    return shot.outcome;
  };
  const auto listed = listed_velocities(settings);
  const double tolerance = settings.quantity("Tolerance", units::kVelocity);
  if (!listed.empty()) {
    for (double v : listed) {
      const Outcome o = stopped ? Outcome::Undecided : shoot(v);
      if (stopped) {  // this speed or an earlier one is unfinished (--report)
        r.not_run += 1;
        continue;
      }
      if (!counts_for_ballistic_limit(o)) {
        log << "warning: " << r.shots.back().directory << " was " << to_string(o)
            << "; it does not count for the ballistic limit" << std::endl;
      }
    }
  } else {
    double lo = settings.quantity("Lower Velocity", units::kVelocity);
    double hi = settings.quantity("Upper Velocity", units::kVelocity);
    const int max_shots = settings.integer("Max Shots");
    auto perforated = [&](double speed) {
      const Outcome o = shoot(speed);
      if (stopped) throw BisectionStopped();
      if (!counts_for_ballistic_limit(o)) {
        throw RunError(r.shots.back().directory + " at " + std::to_string(speed) + " m/s was " +
                       to_string(o) + ", so the bisection cannot go on: see its log; raise End " +
                       "Time or Solver/Maximum Extension (undecided), or aim the impactor at the " +
                       "target (missed), then run again with --resume");
      }
      return o == Outcome::Perforation;
    };
    try {
      if (perforated(lo)) throw RunError("the Lower Velocity perforated: lower it and run again");
      if (!perforated(hi)) {
        throw RunError("the Upper Velocity did not perforate: raise it and run again");
      }
      while (hi - lo > tolerance && static_cast<int>(r.shots.size()) < max_shots) {
        const double mid = 0.5 * (lo + hi);
        (perforated(mid) ? hi : lo) = mid;
      }
    } catch (const BisectionStopped&) {
      r.not_run += 1;  // the rest of the bisection is not planned yet
    }
  }

  // The ensemble, then the added shots: speeds fixed in advance, so that groups can run them
  // in any order.
  if (perturbed > 0 && stopped) {
    log << "== ensemble: not planned yet (" << perturbed << " shots, --report)" << std::endl;
    r.not_run += perturbed;
  } else if (perturbed > 0) {
    if (ensemble > 0 && !r.bracketed) {
      settings.fail("Ensemble Shots",
                    "the nominal shots do not bracket the ballistic limit, so "
                    "there is no V50 to centre the ensemble on; " +
                        bracket_advice(r) + " to Velocities and run again with --resume");
    }
    const double spread = settings.has("Ensemble Spread")
                              ? settings.quantity("Ensemble Spread", units::kVelocity)
                              : 2 * tolerance;
    const auto seed = static_cast<std::uint64_t>(settings.integer("Seed"));
    const std::size_t first = r.shots.size();
    std::vector<Shot> planned(perturbed);
    for (int k = 0; k < perturbed; ++k) {
      Shot& s = planned[k];
      s.impact_velocity =
          k >= ensemble
              ? added[k - ensemble]
              : r.bracket_v50 + (ensemble > 1 ? spread * (2.0 * k / (ensemble - 1) - 1) : 0.0);
      s.directory = shot_name(first + k + 1);
      s.seed = static_cast<std::int64_t>(random::key(seed, kSeedStream, first + k + 1) >> 34) + 1;
    }
    if (ensemble > 0) {
      log << "== ensemble: " << ensemble << " shots from " << planned.front().impact_velocity
          << " to " << planned[ensemble - 1].impact_velocity << " m/s";
    } else {
      log << "== no ensemble";
    }
    if (!added.empty()) log << ", then " << added.size() << " added";
    log << (groups > 1 ? ", " + std::to_string(groups) + " groups of ranks at once" : "")
        << std::endl;
    {
      comm::GroupScope scope(groups);
      std::ostream quiet(nullptr);
      std::ostream& out = comm::world_rank() == 0 ? log : quiet;
      for (int k = 0; k < perturbed; ++k) {
        if (k % groups != scope.group()) continue;
        Shot& s = planned[k];
        const std::string own = directory + "/" + s.directory + "/shot.csv";
        Shot found;
        if (earlier_shot(s, found)) {
          s = found;
          out << "== " << s.directory << ": from shots.csv: " << to_string(s.outcome) << std::endl;
          continue;
        }
        const std::vector<Shot> done = resume ? shared_shot_table(own) : std::vector<Shot>();
        if (!done.empty() && same_shot(done.front(), s)) {
          s = done.front();
          out << "== " << s.directory << ": from its shot.csv: " << to_string(s.outcome)
              << std::endl;
          continue;
        }
        if (report) {
          out << "== " << s.directory << ": " << s.impact_velocity << " m/s, not run (--report)"
              << std::endl;
          continue;
        }
        out << "== " << s.directory << ": " << s.impact_velocity << " m/s, seed " << s.seed
            << std::endl;
        run_shot(setup, s, directory, out, resume);
        if (comm::root()) {  // the group's
          output::write_text_atomically(own, shot_table({s}, static_cast<int>(first) + k + 1));
        }
        out << "   " << to_string(s.outcome) << ", residual velocity " << s.residual_velocity
            << " m/s" << std::endl;
      }
    }
    // Every group has written its shots' rows; read them all back in shot order.
    comm::sum(0.0);
    for (Shot& s : planned) {
      const std::string own = directory + "/" + s.directory + "/shot.csv";
      const std::vector<Shot> row = shared_shot_table(own);
      if (row.empty() && report) {
        r.not_run += 1;
        continue;
      }
      if (row.empty()) throw RunError(own + ": missing after the ensemble");
      s = row.front();
      r.shots.push_back(s);
    }
    update_bracket(r);
    write_table();
    for (const Shot& s : r.shots) {
      if (s.seed > 0 && !counts_for_ballistic_limit(s.outcome)) {
        log << "warning: " << s.directory << " was " << to_string(s.outcome)
            << "; it does not count for the ballistic limit" << std::endl;
      }
    }
  }

  std::vector<double> v;
  std::vector<bool> perforated;
  counted_shots(r.shots, v, perforated);
  if (report && r.shots.empty()) {
    throw RunError(directory + " holds no finished shot of this series (--report runs none)");
  }
  if (r.not_run > 0) {
    log << "partial series: " << r.not_run << " planned shot" << (r.not_run > 1 ? "s" : "")
        << " not run; the estimates below come from the " << r.shots.size() << " finished"
        << std::endl;
  }
  r.probit = fit_probit(v, perforated);
  r.mil_std = mil_std_estimate(r.shots, settings.integer("MIL-STD Pairs"),
                               settings.quantity("MIL-STD Spread", units::kVelocity));
  fit_lambert_jonas(r);
  if (comm::root()) write_results(r, directory);
  const ProbitFit& p = r.probit;
  // Both unit systems, 4 digits (the files keep full precision).
  auto speed = [](double v) {
    if (!std::isfinite(v)) return std::string("unbounded");
    std::ostringstream os;
    os.precision(4);
    os << v << " m/s (" << v / kFoot << " ft/s)";
    return os.str();
  };
  if (p.fitted) {
    log << "V50 = " << speed(p.v50) << ", 95 % interval " << speed(p.v50_low) << " to "
        << speed(p.v50_high) << "; ";
  } else {
    log << "V50 not determined (one kind of outcome); ";
  }
  log << "bracket "
      << (r.highest_stopped > 0 ? speed(r.highest_stopped) : std::string("(no stopped shot)"))
      << " to "
      << (r.lowest_perforated > 0 ? speed(r.lowest_perforated) : std::string("(no perforation)"))
      << "; table in " << directory << "/shots.csv" << std::endl;
  return r;
}

}  // namespace pdimpact
