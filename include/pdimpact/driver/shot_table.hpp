#pragma once
// The shots of a V50 series as CSV (shots.csv; one row per ensemble shot in its own directory),
// read back for --resume. Columns are found by their header names.
#include <string>
#include <vector>

#include "pdimpact/driver/ballistic_limit.hpp"

namespace pdimpact {

/// The table's text: a header and one row per shot, in order (shot numbers from 1).
std::string shot_table(const std::vector<Shot>& shots, int first_number = 1);

/// The shots of a table's `text` (empty text: none). Throws RunError naming `file`, the row and
/// the column of anything it cannot read.
std::vector<Shot> parse_shot_table(const std::string& text, const std::string& file);

}  // namespace pdimpact
