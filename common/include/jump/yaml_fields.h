#pragma once
// Typed, range-checked reads of YAML config fields that collect every problem, so that a bad file fails once
// with the whole list (parameters read once, validated, every problem reported). Shared by the
// robot (common), sim and controller configs.
//
//   const YAML::Node root = loadYamlFile("sim config", path);
//   YamlFieldReader r("sim config", path);
//   c.timestep = r.scalar(root, "timestep", 1e-5, 0.01);
//   const YAML::Node contact = r.section(root, "contact");
//   c.cone = r.choice(contact, "cone", {"elliptic", "pyramidal"});
//   r.finish();  // throws jump::ConfigError("invalid sim config PATH:\n  - ...") if anything was wrong
//
// Messages: "missing field 'KEY'", "KEY = V outside [LO, HI]", "KEY is not a number", "KEY must be a list of N
// numbers", "KEY[i] = V outside [LO, HI]", "KEY must be true or false", "missing section 'KEY'",
// "unknown key KEY". `label` (optional) replaces KEY in messages, e.g. "flight_gains.kp" for a nested field.
// A missing or non-map `parent` reads as missing fields (sections report themselves).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "jump/types.h"

namespace jump {

// The YAML document of a config file; throws ConfigError("cannot read <what> <path>: <reason>").
YAML::Node loadYamlFile(const std::string& what, const std::string& path);

class YamlFieldReader {
 public:
  // `what` names the kind of file in the final error ("robot config"), `path` the file.
  YamlFieldReader(std::string what, std::string path);

  double scalar(const YAML::Node& parent, const char* key, double lo, double hi, const char* label = nullptr);
  Vec3 vec3(const YAML::Node& parent, const char* key, double lo, double hi, const char* label = nullptr);
  // `count` numbers into out[0..count).
  void numbers(const YAML::Node& parent, const char* key, double* out, int count, double lo, double hi,
               const char* label = nullptr);
  bool flag(const YAML::Node& parent, const char* key, const char* label = nullptr);
  std::string text(const YAML::Node& parent, const char* key, const char* label = nullptr);
  // One of `allowed` (the first when missing or wrong).
  std::string choice(const YAML::Node& parent, const char* key, const std::vector<std::string>& allowed,
                     const char* label = nullptr);
  // A required map.
  YAML::Node section(const YAML::Node& parent, const char* key);

  void require(bool ok, const std::string& problem);
  void error(const std::string& problem) { errors_.push_back(problem); }
  // Reports every key of `map` that no read above asked for (almost always a typo) as "unknown key K".
  void rejectUnknownKeys(const YAML::Node& map);

  const std::vector<std::string>& errors() const { return errors_; }
  bool ok() const { return errors_.empty(); }
  // Throws ConfigError("invalid <what> <path>:\n  - problem ...") when any problem was collected.
  void finish() const;

 private:
  std::optional<YAML::Node> field(const YAML::Node& parent, const char* key, const char* label);
  void outside(const std::string& name, double v, double lo, double hi);
  std::string what_, path_;
  std::vector<std::string> errors_;
  std::set<std::string> seen_;
};

}  // namespace jump
