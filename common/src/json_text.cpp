#include "jump/json_text.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace jump {

std::string jsonString(const std::string& text) {
  // nlohmann-json escapes '"', '\' and control characters; invalid UTF-8 is replaced (U+FFFD), not thrown on.
  return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

}  // namespace jump
