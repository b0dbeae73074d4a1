#pragma once
// Reads the Output section (and the Solver's Stop When Decided, which ends a shot's output).
#include <string>

#include "pdimpact/input/section.hpp"
#include "pdimpact/output/output_settings.hpp"

namespace pdimpact {

/// `deck_file` names the default directory (<deck stem>_output). Throws InputError for an
/// unknown or repeated field and for both Snapshots and Snapshot Interval.
OutputSettings read_output_settings(const input::Section& output, const input::Section& solver,
                                    const std::string& deck_file);

}  // namespace pdimpact
