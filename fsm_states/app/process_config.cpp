#include "jump_ctrl/process_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <vector>

#include "jump/config_dir.h"
#include "jump/types.h"

namespace jump::fsm {

std::string defaultProcessConfigPath() { return ::jump::configDir() + "/controller/jump_ctrl.yaml"; }

ProcessConfig loadProcessConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("cannot read process config " + path + ": " + e.what());
  }
  std::vector<std::string> errors;
  ProcessConfig c;
  // A misspelt key would otherwise leave its setting at the default without a word.
  auto only = [&](const YAML::Node& n, const std::string& where, const std::set<std::string>& keys) {
    if (!n || !n.IsMap()) return;
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (!keys.count(k)) errors.push_back("unknown key " + where + k);
    }
  };
  only(root, "", {"lcm_url", "channels", "publish_rates_hz", "max_messages_per_tick", "subscription_queue_capacity",
                  "overrun_warning_interval", "realtime", "scheduling", "command_auth"});
  auto text = [&](const YAML::Node& n, const std::string& key, std::string* out, bool allow_empty) {
    if (!n[key]) return errors.push_back("missing " + key);
    try {
      *out = n[key].as<std::string>();
    } catch (const YAML::Exception&) {
      return errors.push_back(key + " is not a string");
    }
    if (!allow_empty && out->empty()) errors.push_back(key + " must not be empty");
  };
  auto number = [&](const YAML::Node& n, const std::string& key, double lo, double hi, double* out) {
    if (!n[key]) return errors.push_back("missing " + key);
    try {
      *out = n[key].as<double>();
    } catch (const YAML::Exception&) {
      return errors.push_back(key + " is not a number");
    }
    if (!std::isfinite(*out) || *out < lo || *out > hi)
      errors.push_back(key + " = " + std::to_string(*out) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  text(root, "lcm_url", &c.lcm_url, true);
  const YAML::Node ch = root["channels"];
  if (!ch || !ch.IsMap()) {
    errors.push_back("missing channels");
  } else {
    text(ch, "fsm_command", &c.channels.fsm_command, false);
    text(ch, "jump_command", &c.channels.jump_command, false);
    text(ch, "jump_status", &c.channels.jump_status, false);
    text(ch, "leg_control_data", &c.channels.leg_control_data, false);
    text(ch, "leg_control_command", &c.channels.leg_control_command, false);
    text(ch, "state_estimator", &c.channels.state_estimator, false);
    only(ch, "channels.", {"fsm_command", "jump_command", "jump_status", "leg_control_data", "leg_control_command",
                           "state_estimator"});
  }
  const YAML::Node r = root["publish_rates_hz"];
  if (!r || !r.IsMap()) {
    errors.push_back("missing publish_rates_hz");
  } else {
    number(r, "jump_status", 0, 1000, &c.rates.jump_status);
    number(r, "leg_control_data", 0, 1000, &c.rates.leg_control_data);
    number(r, "leg_control_command", 0, 1000, &c.rates.leg_control_command);
    number(r, "state_estimator", 0, 1000, &c.rates.state_estimator);
    only(r, "publish_rates_hz.", {"jump_status", "leg_control_data", "leg_control_command", "state_estimator"});
  }
  // Counts: converted only once in range (a refused -.inf or 1e300 converted to int is undefined behaviour;
  // found by fuzz_config_process). The config is refused anyway when one is out of range.
  auto count = [&](const std::string& key, double lo, double hi, int* out) {
    double v = 0;
    const size_t before = errors.size();
    number(root, key, lo, hi, &v);
    if (errors.size() == before) *out = static_cast<int>(v);
  };
  count("max_messages_per_tick", 1, 1000, &c.max_messages_per_tick);
  count("subscription_queue_capacity", 1, 10000, &c.subscription_queue_capacity);
  number(root, "overrun_warning_interval", 0.01, 3600, &c.overrun_warning_interval);
  if (!root["realtime"]) errors.push_back("missing realtime");
  else {
    try {
      c.realtime = root["realtime"].as<bool>();
    } catch (const YAML::Exception&) {
      errors.push_back("realtime must be true or false");
    }
  }
  const YAML::Node sch = root["scheduling"];
  if (!sch || !sch.IsMap()) {
    errors.push_back("missing scheduling");
  } else {
    auto integer = [&](const std::string& key, double lo, double hi, int* out) {
      double v = 0;
      const size_t before = errors.size();
      number(sch, key, lo, hi, &v);
      if (errors.size() != before) return;
      if (v != std::floor(v)) return errors.push_back("scheduling." + key + " must be an integer");
      *out = static_cast<int>(v);
    };
    integer("fifo_priority", 0, 99, &c.scheduling.fifo_priority);
    integer("cpu", -1, 1023, &c.scheduling.cpu);
    if (!sch["mlockall"]) errors.push_back("missing mlockall");
    else {
      try {
        c.scheduling.lock_memory = sch["mlockall"].as<bool>();
      } catch (const YAML::Exception&) {
        errors.push_back("scheduling.mlockall must be true or false");
      }
    }
    only(sch, "scheduling.", {"fifo_priority", "cpu", "mlockall"});
  }
  const YAML::Node a = root["command_auth"];
  if (!a || !a.IsMap()) {
    errors.push_back("missing command_auth");
  } else {
    text(a, "key_file", &c.command_auth.key_file, true);
    number(a, "timestamp_window", 0.001, 60, &c.command_auth.timestamp_window);
    only(a, "command_auth.", {"key_file", "timestamp_window"});
    const std::string& k = c.command_auth.key_file;
    if (!k.empty() && k.front() != '/') {
      const size_t slash = path.find_last_of('/');
      c.command_auth.key_file = (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + k;
    }
  }
  if (!errors.empty()) {
    std::string msg = "invalid process config " + path + ":";
    for (const auto& e : errors) msg += "\n  - " + e;
    throw ConfigError(msg);
  }
  return c;
}

}  // namespace jump::fsm
