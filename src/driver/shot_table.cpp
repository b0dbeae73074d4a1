#include "pdimpact/driver/shot_table.hpp"

#include <cerrno>
#include <cstdlib>
#include <map>
#include <sstream>

#include "pdimpact/core/error.hpp"

namespace pdimpact {

namespace {
constexpr double kFoot = 0.3048;
constexpr double kDegree = 3.14159265358979323846 / 180;
const char* kHeader =
    "shot,impact_velocity_m_s,impact_velocity_ft_s,residual_velocity_m_s,outcome,"
    "absorbed_energy_J,peak_force_N,wall_time_s,seed,impact_offset_m,obliquity_deg,directory";

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream row(line);
  for (std::string c; std::getline(row, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

std::string shot_table(const std::vector<Shot>& shots, int first_number) {
  std::ostringstream t;
  t.precision(10);
  t << kHeader << "\n";
  for (std::size_t k = 0; k < shots.size(); ++k) {
    const Shot& s = shots[k];
    t << first_number + static_cast<int>(k) << "," << s.impact_velocity << ","
      << s.impact_velocity / kFoot << "," << s.residual_velocity << "," << to_string(s.outcome)
      << "," << s.absorbed_energy << "," << s.peak_force << "," << s.wall_seconds << "," << s.seed
      << "," << s.impact_offset << "," << s.obliquity / kDegree << "," << s.directory << "\n";
  }
  return t.str();
}

std::vector<Shot> parse_shot_table(const std::string& text, const std::string& path) {
  std::vector<Shot> shots;
  if (text.empty()) return shots;
  std::istringstream file(text);
  std::string line;
  std::getline(file, line);
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> names = cells(line);
  for (std::size_t c = 0; c < names.size(); ++c) column[names[c]] = c;
  for (const auto& name : cells(kHeader)) {
    if (!column.count(name)) {
      throw RunError(path + ": not a shots table of this version (no column '" + name +
                     "'); move it away to start the series afresh");
    }
  }
  for (int row = 2; std::getline(file, line); ++row) {
    const std::vector<std::string> cell = cells(line);
    const std::string where = path + ", row " + std::to_string(row);
    if (cell.size() != names.size()) {
      throw RunError(where + ": " + std::to_string(cell.size()) + " columns, the header has " +
                     std::to_string(names.size()));
    }
    auto number = [&](const std::string& name) {
      const std::string& text = cell[column[name]];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || errno == ERANGE) {
        throw RunError(where + ", column " + name + ": '" + text + "' is not a number");
      }
      return v;
    };
    Shot s;
    s.impact_velocity = number("impact_velocity_m_s");
    s.residual_velocity = number("residual_velocity_m_s");
    if (!outcome_from_string(cell[column["outcome"]], s.outcome)) {
      throw RunError(where + ", column outcome: '" + cell[column["outcome"]] +
                     "' is not an outcome");
    }
    s.absorbed_energy = number("absorbed_energy_J");
    s.peak_force = number("peak_force_N");
    s.wall_seconds = number("wall_time_s");
    s.seed = static_cast<std::int64_t>(number("seed"));
    s.impact_offset = number("impact_offset_m");
    s.obliquity = number("obliquity_deg") * kDegree;
    s.directory = cell[column["directory"]];
    shots.push_back(s);
  }
  return shots;
}

}  // namespace pdimpact
