#include "jump_cli/json.h"

#include <cstdio>

namespace jump::cli {

std::string dumpJson(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

void printJson(const Json& j) {
  const std::string text = dumpJson(j);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

Json jsonVec3(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json parseJson(const std::string& text) { return Json::parse(text); }

}  // namespace jump::cli
