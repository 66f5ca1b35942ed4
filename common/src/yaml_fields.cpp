#include "jump/yaml_fields.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace jump {

YAML::Node loadYamlFile(const std::string& what, const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("cannot read " + what + " " + path + ": " + e.what());
  }
}

namespace {

bool isMap(const YAML::Node& n) { return n.IsDefined() && n.IsMap(); }

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// A map key as text; a list or map used as a key (never known) reads as "?".
std::string keyText(const YAML::Node& key) { return key.IsScalar() ? key.Scalar() : std::string("?"); }

// A YAML integer: [-+]digits or 0x hex digits, nothing else (`sign` false: no sign), in the range of T.
template <class T>
std::optional<T> parseInteger(const std::string& s, bool sign) {
  size_t i = sign && s.size() > 0 && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  int base = 10;
  if (s.size() > i + 2 && s[i] == '0' && (s[i + 1] == 'x' || s[i + 1] == 'X')) {
    base = 16;
    i += 2;
  }
  if (i == s.size()) return std::nullopt;
  for (size_t k = i; k < s.size(); ++k) {
    const char c = s[k];
    const bool digit = (c >= '0' && c <= '9') ||
                       (base == 16 && ((c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F')));
    if (!digit) return std::nullopt;
  }
  errno = 0;
  const T v = sign ? static_cast<T>(std::strtoll(s.c_str(), nullptr, base))
                   : static_cast<T>(std::strtoull(s.c_str(), nullptr, base));
  if (errno == ERANGE) return std::nullopt;
  return v;
}

}  // namespace

YamlFieldReader::YamlFieldReader(std::string what, std::string path) : what_(std::move(what)), path_(std::move(path)) {}

// Nodes are looked up by their position in the text first (a file of many maps stays linear), then by identity.
const YamlFieldReader::MapRecord* YamlFieldReader::find(const YAML::Node& n) const {
  if (!n.IsDefined()) return nullptr;
  const auto [begin, end] = by_position_.equal_range(n.Mark().pos);
  for (auto it = begin; it != end; ++it)
    if (maps_[it->second].node.is(n)) return &maps_[it->second];
  return nullptr;
}

YamlFieldReader::MapRecord* YamlFieldReader::record(const YAML::Node& n) {
  if (!n.IsDefined()) return nullptr;
  if (const MapRecord* m = find(n)) return const_cast<MapRecord*>(m);
  by_position_.emplace(n.Mark().pos, maps_.size());
  maps_.push_back(MapRecord{n, "", {}});
  return &maps_.back();
}

void YamlFieldReader::registerChild(const YAML::Node& child, const std::string& path) {
  if (MapRecord* m = record(child)) m->path = path;
}

std::string YamlFieldReader::path(const YAML::Node& map) const {
  const MapRecord* m = find(map);
  return m ? m->path : std::string();
}

std::string YamlFieldReader::name(const YAML::Node& parent, const char* key) const { return join(path(parent), key); }

std::string YamlFieldReader::fieldName(const YAML::Node& parent, const char* key, const char* label) const {
  return label ? std::string(label) : name(parent, key);
}

std::optional<YAML::Node> YamlFieldReader::field(const YAML::Node& parent, const char* key, const char* label) {
  if (MapRecord* m = record(parent)) m->seen.insert(key);
  // Copy-construct (never assign: assigning a missing node throws in yaml-cpp).
  const YAML::Node n = isMap(parent) ? parent[key] : YAML::Node();
  if (!isMap(parent) || !n) {
    errors_.push_back("missing field '" + fieldName(parent, key, label) + "'");
    return std::nullopt;
  }
  return n;
}

bool YamlFieldReader::has(const YAML::Node& parent, const char* key) {
  if (!isMap(parent)) return false;
  record(parent)->seen.insert(key);
  return static_cast<bool>(parent[key]);
}

void YamlFieldReader::outside(const std::string& name, double v, double lo, double hi) {
  std::ostringstream os;
  os << name << " = " << v << " outside [" << lo << ", " << hi << "]";
  errors_.push_back(os.str());
}

// The number of `n`: "NAME is not a number" (nullopt) or, when not finite or outside [lo, hi], "NAME = V outside
// [LO, HI]" (the value is returned: the caller decides what stands in for it).
std::optional<double> YamlFieldReader::number(const YAML::Node& n, const std::string& name, double lo, double hi) {
  double v = 0;
  try {
    if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
    v = n.as<double>();  // the whole text must be a number (yaml-cpp refuses "1.5x", "", "abc")
  } catch (const YAML::Exception&) {
    errors_.push_back(name + " is not a number");
    return std::nullopt;
  }
  if (!std::isfinite(v) || v < lo || v > hi) outside(name, v, lo, hi);
  return v;
}

double YamlFieldReader::scalar(const YAML::Node& parent, const char* key, double lo, double hi, const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return 0.0;
  const auto v = number(*f, fieldName(parent, key, label), lo, hi);
  if (!v) return 0.0;
  // refused when outside anyway; an in-range value keeps a caller's conversion to int defined
  return std::isfinite(*v) && *v >= lo && *v <= hi ? *v : lo;
}

std::optional<std::string> YamlFieldReader::integerText(const YAML::Node& parent, const char* key, const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return std::nullopt;
  if (!f->IsScalar()) {
    errors_.push_back(fieldName(parent, key, label) + " is not an integer");
    return std::nullopt;
  }
  return f->Scalar();
}

long long YamlFieldReader::integer(const YAML::Node& parent, const char* key, long long lo, long long hi,
                                   long long fallback, const char* label) {
  const auto s = integerText(parent, key, label);
  if (!s) return fallback;
  const std::string n = fieldName(parent, key, label);
  const std::optional<long long> v = parseInteger<long long>(*s, true);
  if (!v) {
    errors_.push_back(n + " is not an integer");
    return fallback;
  }
  if (*v < lo || *v > hi) {
    errors_.push_back(n + " = " + std::to_string(*v) + " outside [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
    return fallback;
  }
  return *v;
}

uint64_t YamlFieldReader::unsignedInteger(const YAML::Node& parent, const char* key, uint64_t hi, uint64_t fallback,
                                          const char* label) {
  const auto s = integerText(parent, key, label);
  if (!s) return fallback;
  const std::string n = fieldName(parent, key, label);
  const std::optional<uint64_t> v = parseInteger<uint64_t>(*s, false);
  if (!v) {
    errors_.push_back(n + " is not an integer");
    return fallback;
  }
  if (*v > hi) {
    errors_.push_back(n + " = " + std::to_string(*v) + " outside [0, " + std::to_string(hi) + "]");
    return fallback;
  }
  return *v;
}

void YamlFieldReader::numbers(const YAML::Node& parent, const char* key, double* out, int count, double lo, double hi,
                              const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return;
  const YAML::Node& n = *f;
  const std::string name = fieldName(parent, key, label);
  if (!n.IsSequence() || static_cast<int>(n.size()) != count) {
    errors_.push_back(name + " must be a list of " + std::to_string(count) + " numbers");
    return;
  }
  for (int i = 0; i < count; ++i) out[i] = number(n[i], name + "[" + std::to_string(i) + "]", lo, hi).value_or(0.0);
}

Vec3 YamlFieldReader::vec3(const YAML::Node& parent, const char* key, double lo, double hi, const char* label) {
  Vec3 v = Vec3::Zero();
  numbers(parent, key, v.data(), 3, lo, hi, label);
  return v;
}

namespace {

// The pair of `n` named `name`, its problems appended to `errors`.
std::array<double, 2> readPair(const YAML::Node& n, const std::string& name, double lo, double hi,
                               YamlFieldReader::PairOrder order, std::vector<std::string>* errors) {
  std::array<double, 2> p{0.0, 0.0};
  try {
    if (!n.IsSequence() || n.size() != 2 || !n[0].IsScalar() || !n[1].IsScalar()) throw YAML::BadConversion(n.Mark());
    p = {n[0].as<double>(), n[1].as<double>()};
  } catch (const YAML::Exception&) {
    errors->push_back(name + " must be a list of 2 numbers");
    return p;
  }
  for (const double v : p) {
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream os;
      os << name << " = [" << p[0] << ", " << p[1] << "] outside [" << lo << ", " << hi << "]";
      errors->push_back(os.str());
      return p;
    }
  }
  using Order = YamlFieldReader::PairOrder;
  if (order == Order::kBelow && !(p[0] < p[1])) errors->push_back(name + ": lower must be below upper");
  if (order == Order::kNotAbove && !(p[0] <= p[1])) errors->push_back(name + ": lower must not exceed upper");
  return p;
}

}  // namespace

std::array<double, 2> YamlFieldReader::pair(const YAML::Node& parent, const char* key, double lo, double hi,
                                            PairOrder order, const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return {0.0, 0.0};
  return readPair(*f, fieldName(parent, key, label), lo, hi, order, &errors_);
}

std::optional<YAML::Node> YamlFieldReader::listField(const YAML::Node& parent, const char* key, const char* label,
                                                     const char* of) {
  const auto f = field(parent, key, label);
  if (f && !f->IsSequence()) {
    errors_.push_back(fieldName(parent, key, label) + " must be a list of " + of);
    return std::nullopt;
  }
  return f;
}

std::vector<std::array<double, 2>> YamlFieldReader::pairList(const YAML::Node& parent, const char* key, double lo,
                                                             double hi, PairOrder order, const char* label) {
  std::vector<std::array<double, 2>> out;
  const auto f = listField(parent, key, label, "pairs of numbers");
  if (!f) return out;
  const std::string name = fieldName(parent, key, label);
  for (size_t i = 0; i < f->size(); ++i)
    out.push_back(readPair((*f)[i], name + "[" + std::to_string(i) + "]", lo, hi, order, &errors_));
  return out;
}

std::vector<std::array<double, 2>> YamlFieldReader::pairs(const YAML::Node& parent, const char* key, size_t count,
                                                          double lo, double hi, PairOrder order, const char* label) {
  const std::string name = fieldName(parent, key, label);
  const bool list = isMap(parent) && parent[key] && parent[key].IsSequence();
  if (list && parent[key].size() != count) {
    if (MapRecord* m = record(parent)) m->seen.insert(key);
    errors_.push_back(name + " must be a list of " + std::to_string(count) + " [lower, upper] pairs");
    return std::vector<std::array<double, 2>>(count, std::array<double, 2>{0.0, 0.0});
  }
  std::vector<std::array<double, 2>> out = pairList(parent, key, lo, hi, order, label);
  out.resize(count, std::array<double, 2>{0.0, 0.0});
  return out;
}

bool YamlFieldReader::flag(const YAML::Node& parent, const char* key, const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return false;
  try {
    if (!f->IsScalar()) throw YAML::BadConversion(f->Mark());
    return f->as<bool>();
  } catch (const YAML::Exception&) {
    errors_.push_back(fieldName(parent, key, label) + " must be true or false");
    return false;
  }
}

std::string YamlFieldReader::text(const YAML::Node& parent, const char* key, const char* label) {
  const auto f = field(parent, key, label);
  if (!f) return std::string();
  try {
    return f->as<std::string>();
  } catch (const YAML::Exception&) {
    errors_.push_back(fieldName(parent, key, label) + " must be text");
    return std::string();
  }
}

std::vector<std::string> YamlFieldReader::texts(const YAML::Node& parent, const char* key, const char* label) {
  std::vector<std::string> out;
  const auto f = listField(parent, key, label, "texts");
  if (!f) return out;
  const std::string name = fieldName(parent, key, label);
  for (size_t i = 0; i < f->size(); ++i) {
    const YAML::Node e = (*f)[i];
    if (!e.IsScalar()) {
      errors_.push_back(name + "[" + std::to_string(i) + "] must be text");
      continue;
    }
    out.push_back(e.Scalar());
  }
  return out;
}

std::string YamlFieldReader::choice(const YAML::Node& parent, const char* key, const std::vector<std::string>& allowed,
                                    const char* label) {
  const std::string fallback = allowed.empty() ? std::string() : allowed.front();
  const auto f = field(parent, key, label);
  if (!f) return fallback;
  std::string v;
  try {
    v = f->as<std::string>();
  } catch (const YAML::Exception&) {
  }
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
  errors_.push_back(fieldName(parent, key, label) + " = '" + v + "' is not one of " + list);
  return fallback;
}

YAML::Node YamlFieldReader::section(const YAML::Node& parent, const char* key) {
  if (MapRecord* m = record(parent)) m->seen.insert(key);
  const YAML::Node n = isMap(parent) ? parent[key] : YAML::Node();
  if (!isMap(n)) {
    errors_.push_back("missing section '" + name(parent, key) + "'");
    return n;
  }
  registerChild(n, name(parent, key));
  return n;
}

YAML::Node YamlFieldReader::sequence(const YAML::Node& parent, const char* key, size_t min_size) {
  const auto f = field(parent, key, nullptr);
  if (!f) return YAML::Node(YAML::NodeType::Undefined);
  const std::string n = name(parent, key);
  if (!f->IsSequence() || f->size() < min_size) {
    errors_.push_back(n + " must be a list" +
                      (min_size > 0 ? " of at least " + std::to_string(min_size) + " element(s)" : std::string()));
    return YAML::Node(YAML::NodeType::Undefined);
  }
  registerChild(*f, n);
  return *f;
}

YAML::Node YamlFieldReader::element(const YAML::Node& sequence, size_t i) {
  if (!sequence.IsDefined() || !sequence.IsSequence() || i >= sequence.size())
    return YAML::Node(YAML::NodeType::Undefined);
  const std::string n = path(sequence) + "[" + std::to_string(i) + "]";
  const YAML::Node e = sequence[i];
  if (!isMap(e)) {
    errors_.push_back(n + " must be a map");
    return YAML::Node(YAML::NodeType::Undefined);
  }
  registerChild(e, n);
  return e;
}

std::vector<std::string> YamlFieldReader::keys(const YAML::Node& map) {
  std::vector<std::string> out;
  if (!isMap(map)) return out;
  MapRecord* m = record(map);
  for (const auto& kv : map) {
    out.push_back(keyText(kv.first));
    m->seen.insert(out.back());
  }
  return out;
}

void YamlFieldReader::require(bool ok, const std::string& problem) {
  if (!ok) errors_.push_back(problem);
}

void YamlFieldReader::rejectUnknownKeys(const YAML::Node& map) {
  if (!isMap(map)) return;
  const MapRecord* m = find(map);
  for (const auto& kv : map) {
    const std::string k = keyText(kv.first);
    if (!m || !m->seen.count(k)) errors_.push_back("unknown key " + join(path(map), k));
  }
}

void YamlFieldReader::rejectUnknownKeys() {
  // By index: the records stay, rejectUnknownKeys(map) only reads them.
  for (size_t i = 0; i < maps_.size(); ++i) {
    const YAML::Node n = maps_[i].node;
    if (isMap(n)) rejectUnknownKeys(n);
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
