// The few JSON value writers the command-line tools need for their one-object --json summaries
// (jump_planner plan/select, sim_jump). Output is valid JSON: strings are escaped, non-finite numbers are null.
#pragma once

#include <string>

namespace jump {

// A quoted JSON string: '"' and '\' escaped, control characters as \n, \t, \r or \u00XX.
std::string jsonString(const std::string& text);

// A JSON number with 10 significant digits; NaN and infinities become null (JSON has no such numbers).
std::string jsonNumber(double value);

}  // namespace jump
