#include "pdimpact/input/deck_fingerprint.hpp"

#include <sstream>
#include <string>

namespace pdimpact::input {

namespace {

void write_values(const Teuchos::ParameterList& list, const std::string& path, std::ostream& os) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const Teuchos::ParameterEntry& entry = list.entry(it);
    if (entry.isList()) {
      write_values(Teuchos::getValue<Teuchos::ParameterList>(entry), path + name + "/", os);
      continue;
    }
    os << path << name << "=";
    entry.leftshift(os, false);
    os << "\n";
  }
}

}  // namespace

std::uint64_t deck_fingerprint(const Teuchos::ParameterList& deck) {
  Teuchos::ParameterList physics(deck);
  physics.remove("Output", false);
  physics.remove("Ballistic Limit", false);
  physics.remove("Title", false);
  if (physics.isSublist("Discretization")) {
    physics.sublist("Discretization").remove("Memory Limit MiB", false);
  }
  if (physics.isSublist("Solver")) {
    Teuchos::ParameterList& solver = physics.sublist("Solver");
    for (const char* name :
         {"End Time", "Number of Steps", "Stop When Decided", "Rebound At Reversal",
          "Perforation When Path Clear", "Maximum Extension", "Rest Speed Fraction"}) {
      solver.remove(name, false);
    }
  }
  std::ostringstream os;
  os.precision(17);
  write_values(physics, "", os);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : os.str()) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h >> 11;
}

}  // namespace pdimpact::input
