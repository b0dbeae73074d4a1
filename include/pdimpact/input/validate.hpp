#pragma once
// Checks a ParameterList against a Schema and fills in defaults. Every problem is collected, so a
// user fixes a deck in one pass instead of one error per run.
#include <Teuchos_ParameterList.hpp>
#include <string>
#include <vector>

#include "pdimpact/input/schema.hpp"

namespace pdimpact::input {

struct Issue {
  std::string path;     // "Materials/steel/Density"
  std::string message;  // what is wrong and what was expected
};

/// Validates `list` (at `path`, "" for the deck root) against `schema`; writes defaults for
/// absent parameters and creates absent fixed sublists. Returns the problems found.
std::vector<Issue> validate(Teuchos::ParameterList& list, const Schema& schema,
                            const std::string& path = "");

/// Parses a "<number> dx" grid multiple; returns false when `text` is not of that form.
bool parse_grid_multiple(const std::string& text, double& multiple);

}  // namespace pdimpact::input
