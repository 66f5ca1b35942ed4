#pragma once
// JSON output of the programs (--json, reports): nlohmann-json, keys in the order they are set. A NaN or an
// infinity is written as null (JSON has no such numbers), strings are escaped and invalid UTF-8 is replaced,
// so every output parses (python3 -m json.tool; tests/cli).
#include <nlohmann/json.hpp>

#include <string>

#include "jump/types.h"

namespace jump::cli {

using Json = nlohmann::ordered_json;

// One line of JSON text.
std::string dumpJson(const Json& j);
// dumpJson(j) and a newline on stdout, flushed.
void printJson(const Json& j);
// [x, y, z].
Json jsonVec3(const Vec3& v);
// JSON text that another part of the project wrote (e.g. jump::sim::metricsJson), as a value to embed.
Json parseJson(const std::string& text);

}  // namespace jump::cli
