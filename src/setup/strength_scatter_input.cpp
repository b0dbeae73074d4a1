#include "pdimpact/setup/strength_scatter_input.hpp"

namespace pdimpact {

input::SchemaPtr strength_scatter_schema() {
  using namespace input;
  auto s = std::make_shared<Schema>(
      "Scatter of the failure strains: each limit (PMB: a node's critical stretch; lamina: a "
      "fibre or matrix bond's tension and compression strains) times a log-normal factor of "
      "mean 1. `pdimpact v50` draws a new Seed for each ensemble shot.");
  s->real("Coefficient Of Variation", "Standard deviation / mean of the factor", "0.05",
          between(0.0, 0.5))
      .integer("Seed", "Seed of the factors; the same seed and deck give the same model", "1",
               at_least(0));
  return s;
}

StrengthScatter read_strength_scatter(const input::Section& s) {
  StrengthScatter scatter;
  scatter.coefficient_of_variation = s.real("Coefficient Of Variation");
  scatter.seed = static_cast<std::uint64_t>(s.integer("Seed"));
  return scatter;
}

}  // namespace pdimpact
