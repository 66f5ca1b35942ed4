// Two JSON value writers for text that is not a whole JSON document (CSV cells, test messages). Whole JSON
// outputs (--json, reports) are built with nlohmann-json (jump_cli/json.h). Output is valid JSON: strings are
// escaped, non-finite numbers are null.
#pragma once

#include <string>

namespace jump {

// A quoted JSON string: '"' and '\' escaped, control characters as \n, \t, \r or \u00XX, invalid UTF-8
// replaced by U+FFFD.
std::string jsonString(const std::string& text);

// A JSON number with 10 significant digits; NaN and infinities become null (JSON has no such numbers).
std::string jsonNumber(double value);

}  // namespace jump
