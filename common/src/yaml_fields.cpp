#include "jump/yaml_fields.h"

#include <cmath>
#include <sstream>

namespace jump {

YAML::Node loadYamlFile(const std::string& what, const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("cannot read " + what + " " + path + ": " + e.what());
  }
}

YamlFieldReader::YamlFieldReader(std::string what, std::string path) : what_(std::move(what)), path_(std::move(path)) {}

std::optional<YAML::Node> YamlFieldReader::field(const YAML::Node& parent, const char* key, const char* label) {
  seen_.insert(key);
  // Copy-construct (never assign: assigning a missing node throws in yaml-cpp).
  const YAML::Node n = parent && parent.IsMap() ? parent[key] : YAML::Node();
  if (!parent || !parent.IsMap() || !n) {
    errors_.push_back(std::string("missing field '") + (label ? label : key) + "'");
    return std::nullopt;
  }
  return n;
}

void YamlFieldReader::outside(const std::string& name, double v, double lo, double hi) {
  std::ostringstream os;
  os << name << " = " << v << " outside [" << lo << ", " << hi << "]";
  errors_.push_back(os.str());
}

double YamlFieldReader::scalar(const YAML::Node& parent, const char* key, double lo, double hi, const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return 0.0;
  const YAML::Node& n = *f;
  const std::string name = label ? label : key;
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      outside(name, v, lo, hi);
      return lo;  // refused anyway; an in-range value keeps a caller's conversion to int defined
    }
    return v;
  } catch (const YAML::Exception&) {
    errors_.push_back(name + " is not a number");
    return 0.0;
  }
}

void YamlFieldReader::numbers(const YAML::Node& parent, const char* key, double* out, int count, double lo, double hi,
                              const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return;
  const YAML::Node& n = *f;
  const std::string name = label ? label : key;
  if (!n.IsSequence() || static_cast<int>(n.size()) != count) {
    errors_.push_back(name + " must be a list of " + std::to_string(count) + " numbers");
    return;
  }
  for (int i = 0; i < count; ++i) {
    const std::string element = name + "[" + std::to_string(i) + "]";
    try {
      out[i] = n[i].as<double>();
    } catch (const YAML::Exception&) {
      errors_.push_back(element + " is not a number");
      out[i] = 0.0;
      continue;
    }
    if (!std::isfinite(out[i]) || out[i] < lo || out[i] > hi) outside(element, out[i], lo, hi);
  }
}

Vec3 YamlFieldReader::vec3(const YAML::Node& parent, const char* key, double lo, double hi, const char* label) {
  Vec3 v = Vec3::Zero();
  numbers(parent, key, v.data(), 3, lo, hi, label);
  return v;
}

bool YamlFieldReader::flag(const YAML::Node& parent, const char* key, const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return false;
  const YAML::Node& n = *f;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    errors_.push_back(std::string(label ? label : key) + " must be true or false");
    return false;
  }
}

std::string YamlFieldReader::text(const YAML::Node& parent, const char* key, const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return std::string();
  const YAML::Node& n = *f;
  try {
    return n.as<std::string>();
  } catch (const YAML::Exception&) {
    errors_.push_back(std::string(label ? label : key) + " must be text");
    return std::string();
  }
}

std::string YamlFieldReader::choice(const YAML::Node& parent, const char* key, const std::vector<std::string>& allowed,
                                    const char* label) {
  const std::string fallback = allowed.empty() ? std::string() : allowed.front();
  const auto f = field(parent, key, label);
  if (!f) return fallback;
  const YAML::Node& n = *f;
  std::string v;
  try {
    v = n.as<std::string>();
  } catch (const YAML::Exception&) {
  }
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
  errors_.push_back(std::string(label ? label : key) + " = '" + v + "' is not one of " + list);
  return fallback;
}

YAML::Node YamlFieldReader::section(const YAML::Node& parent, const char* key) {
  seen_.insert(key);
  const YAML::Node n = parent && parent.IsMap() ? parent[key] : YAML::Node();
  if (!n || !n.IsMap()) errors_.push_back(std::string("missing section '") + key + "'");
  return n;
}

void YamlFieldReader::require(bool ok, const std::string& problem) {
  if (!ok) errors_.push_back(problem);
}

void YamlFieldReader::rejectUnknownKeys(const YAML::Node& map) {
  if (!map || !map.IsMap()) return;
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (!seen_.count(k)) errors_.push_back("unknown key " + k);
  }
}

void YamlFieldReader::finish() const {
  if (errors_.empty()) return;
  std::ostringstream os;
  os << "invalid " << what_ << " " << path_ << ":";
  for (const auto& e : errors_) os << "\n  - " << e;
  throw ConfigError(os.str());
}

}  // namespace jump
