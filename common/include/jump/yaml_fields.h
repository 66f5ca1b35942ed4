#pragma once
// The config reader: typed, range-checked reads of YAML config fields that collect every problem, so that a bad
// file fails once with the whole list (parameters read once, validated, every problem reported). Every config
// loader reads through it (robot, sim, controller, planner, CAN, process, study suite, library spec, the library
// index's entries).
//
//   const YAML::Node root = loadYamlFile("sim config", path);
//   YamlFieldReader r("sim config", path);
//   c.timestep = r.scalar(root, "timestep", 1e-5, 0.01);
//   const YAML::Node contact = r.section(root, "contact");
//   c.cone = r.choice(contact, "cone", {"elliptic", "pyramidal"});
//   if (r.has(contact, "margin")) c.margin = r.scalar(contact, "margin", 0, 0.1);   // an optional field
//   r.rejectUnknownKeys();  // every key of every map read that no read asked for (almost always a typo)
//   r.finish();  // throws jump::ConfigError("invalid sim config PATH:\n  - ...") if anything was wrong
//
// Fields are named by their key path: a map read with section() or element() prefixes its fields, e.g.
// "contact.cone", "tasks[2].distance". Messages: "missing field 'KEY'", "KEY = V outside [LO, HI]", "KEY is not
// a number", "KEY is not an integer", "KEY must be a list of N numbers", "KEY[i] = V outside [LO, HI]", "KEY
// must be a list of 2 numbers" (a pair), "KEY: lower must be below upper", "KEY must be true or false",
// "missing section 'KEY'", "KEY must be a list", "unknown key KEY". `label` (optional) replaces KEY in
// messages. A missing or non-map `parent` reads as missing fields (sections report themselves). Numbers are
// strict: text, an empty value, a trailing character or a non-finite value is an error, never 0.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "jump/types.h"

namespace jump {

// The YAML document of a config file; throws ConfigError("cannot read <what> <path>: <reason>").
YAML::Node loadYamlFile(const std::string& what, const std::string& path);

class YamlFieldReader {
 public:
  // How the two numbers of a [lower, upper] pair must compare.
  enum class PairOrder { kBelow, kNotAbove, kAny };  // lower < upper, lower <= upper, either

  // `what` names the kind of file in the final error ("robot config"), `path` the file.
  YamlFieldReader(std::string what, std::string path);

  double scalar(const YAML::Node& parent, const char* key, double lo, double hi, const char* label = nullptr);
  // A whole number (decimal or 0x hexadecimal) in [lo, hi]; `fallback` when it is missing or wrong.
  long long integer(const YAML::Node& parent, const char* key, long long lo, long long hi, long long fallback = 0,
                    const char* label = nullptr);
  // The same for the full unsigned 64-bit range (seeds, CRCs), no sign.
  uint64_t unsignedInteger(const YAML::Node& parent, const char* key, uint64_t hi, uint64_t fallback = 0,
                           const char* label = nullptr);
  Vec3 vec3(const YAML::Node& parent, const char* key, double lo, double hi, const char* label = nullptr);
  // `count` numbers into out[0..count).
  void numbers(const YAML::Node& parent, const char* key, double* out, int count, double lo, double hi,
               const char* label = nullptr);
  // A [lower, upper] pair, both in [lo, hi], ordered as `order` says.
  std::array<double, 2> pair(const YAML::Node& parent, const char* key, double lo, double hi,
                             PairOrder order = PairOrder::kBelow, const char* label = nullptr);
  // A list of `count` such pairs (KEY[i] in messages).
  std::vector<std::array<double, 2>> pairs(const YAML::Node& parent, const char* key, size_t count, double lo,
                                           double hi, PairOrder order = PairOrder::kBelow,
                                           const char* label = nullptr);
  // A list of any length of such pairs.
  std::vector<std::array<double, 2>> pairList(const YAML::Node& parent, const char* key, double lo, double hi,
                                              PairOrder order = PairOrder::kBelow, const char* label = nullptr);
  bool flag(const YAML::Node& parent, const char* key, const char* label = nullptr);
  std::string text(const YAML::Node& parent, const char* key, const char* label = nullptr);
  // A list of texts.
  std::vector<std::string> texts(const YAML::Node& parent, const char* key, const char* label = nullptr);
  // One of `allowed` (the first when missing or wrong).
  std::string choice(const YAML::Node& parent, const char* key, const std::vector<std::string>& allowed,
                     const char* label = nullptr);
  // A required map; its fields are named "KEY.field".
  YAML::Node section(const YAML::Node& parent, const char* key);
  // A required list (any length unless `min_size`); read its maps with element(). An undefined node (false) when
  // it is missing or no such list.
  YAML::Node sequence(const YAML::Node& parent, const char* key, size_t min_size = 0);
  // Map element i of a list read by sequence(); its fields are named "KEY[i].field". A non-map is reported, and
  // an undefined node (false) returned.
  YAML::Node element(const YAML::Node& sequence, size_t i);
  // The keys of `map` (names chosen by the file, e.g. the motor models), all taken as known.
  std::vector<std::string> keys(const YAML::Node& map);
  // Whether `parent` has `key`, which is then known (an optional field; nothing is reported).
  bool has(const YAML::Node& parent, const char* key);

  // The key path of `key` in `parent` ("solver.population"), for messages of the caller's own checks.
  std::string name(const YAML::Node& parent, const char* key) const;
  // The key path of a map read with section() or element() ("tasks[2]"; "" for the root).
  std::string path(const YAML::Node& map) const;
  void require(bool ok, const std::string& problem);
  void error(const std::string& problem) { errors_.push_back(problem); }
  // Reports every key of `map` that no read above asked for as "unknown key PATH".
  void rejectUnknownKeys(const YAML::Node& map);
  // The same for every map read (the parents of every read, the sections and elements).
  void rejectUnknownKeys();

  const std::vector<std::string>& errors() const { return errors_; }
  bool ok() const { return errors_.empty(); }
  // Throws ConfigError("invalid <what> <path>:\n  - problem ...") when any problem was collected.
  void finish() const;

 private:
  struct MapRecord {
    YAML::Node node;
    std::string path;            // "" for the root
    std::set<std::string> seen;  // keys some read asked for
  };
  const MapRecord* find(const YAML::Node& n) const;
  MapRecord* record(const YAML::Node& n);  // nullptr for a missing node
  void registerChild(const YAML::Node& child, const std::string& path);
  std::string fieldName(const YAML::Node& parent, const char* key, const char* label) const;
  std::optional<YAML::Node> field(const YAML::Node& parent, const char* key, const char* label);
  // A required list: "KEY must be a list of <of>" when it is none.
  std::optional<YAML::Node> listField(const YAML::Node& parent, const char* key, const char* label, const char* of);
  std::optional<double> number(const YAML::Node& n, const std::string& name, double lo, double hi);
  // The text of an integer field (nullopt: reported missing or "NAME is not an integer").
  std::optional<std::string> integerText(const YAML::Node& parent, const char* key, const char* label);
  void outside(const std::string& name, double v, double lo, double hi);
  std::string what_, path_;
  std::vector<std::string> errors_;
  std::vector<MapRecord> maps_;
  std::unordered_multimap<int, size_t> by_position_;  // a node's position in the text -> its records (find())
};

}  // namespace jump
