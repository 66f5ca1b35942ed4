#include "jump_ctrl/process_config.h"

#include <yaml-cpp/yaml.h>

#include "jump/config_dir.h"
#include "jump/yaml_fields.h"

namespace jump::fsm {

std::string defaultProcessConfigPath() { return ::jump::configDir() + "/controller/jump_ctrl.yaml"; }

namespace {

// A name that must not be empty.
std::string channelName(YamlFieldReader& r, const YAML::Node& channels, const char* key) {
  std::string name = r.text(channels, key);
  if (r.has(channels, key) && name.empty()) r.error(r.name(channels, key) + " must not be empty");
  return name;
}

void readChannels(YamlFieldReader& r, const YAML::Node& root, ChannelNames* c) {
  const YAML::Node n = r.section(root, "channels");
  c->fsm_command = channelName(r, n, "fsm_command");
  c->jump_command = channelName(r, n, "jump_command");
  c->jump_status = channelName(r, n, "jump_status");
  c->leg_control_data = channelName(r, n, "leg_control_data");
  c->leg_control_command = channelName(r, n, "leg_control_command");
  c->state_estimator = channelName(r, n, "state_estimator");
}

void readRates(YamlFieldReader& r, const YAML::Node& root, PublishRates* c) {
  const YAML::Node n = r.section(root, "publish_rates_hz");
  c->jump_status = r.scalar(n, "jump_status", 0, 1000);
  c->leg_control_data = r.scalar(n, "leg_control_data", 0, 1000);
  c->leg_control_command = r.scalar(n, "leg_control_command", 0, 1000);
  c->state_estimator = r.scalar(n, "state_estimator", 0, 1000);
}

void readScheduling(YamlFieldReader& r, const YAML::Node& root, RealtimeOptions* c) {
  const YAML::Node n = r.section(root, "scheduling");
  c->fifo_priority = static_cast<int>(r.integer(n, "fifo_priority", 0, 99, c->fifo_priority));
  c->cpu = static_cast<int>(r.integer(n, "cpu", -1, 1023, c->cpu));
  c->lock_memory = r.flag(n, "mlockall");
}

// The key file is relative to the config file's folder unless absolute.
void readCommandAuth(YamlFieldReader& r, const YAML::Node& root, const std::string& path, CommandAuthConfig* c) {
  const YAML::Node n = r.section(root, "command_auth");
  c->key_file = r.text(n, "key_file");
  c->timestamp_window = r.scalar(n, "timestamp_window", 0.001, 60);
  const std::string& k = c->key_file;
  if (!k.empty() && k.front() != '/') {
    const size_t slash = path.find_last_of('/');
    c->key_file = (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + k;
  }
}

// Both keys are optional: without online_planning the back end decides (apps/jump_ctrl/jump_ctrl.cpp).
void readOnlinePlanning(YamlFieldReader& r, const YAML::Node& root, OnlinePlanningConfig* c) {
  if (r.has(root, "online_planning")) c->enabled = r.flag(root, "online_planning");
  if (r.has(root, "online_planning_budget"))
    c->budget = r.integer(root, "online_planning_budget", 0, 100'000'000, c->budget);
}

}  // namespace

ProcessConfig loadProcessConfig(const std::string& path) {
  const YAML::Node root = loadYamlFile("process config", path);
  YamlFieldReader r("process config", path);
  ProcessConfig c;
  c.lcm_url = r.text(root, "lcm_url");
  readChannels(r, root, &c.channels);
  readRates(r, root, &c.rates);
  c.max_messages_per_tick =
      static_cast<int>(r.integer(root, "max_messages_per_tick", 1, 1000, c.max_messages_per_tick));
  c.subscription_queue_capacity =
      static_cast<int>(r.integer(root, "subscription_queue_capacity", 1, 10000, c.subscription_queue_capacity));
  c.overrun_warning_interval = r.scalar(root, "overrun_warning_interval", 0.01, 3600);
  c.realtime = r.flag(root, "realtime");
  readScheduling(r, root, &c.scheduling);
  readCommandAuth(r, root, path, &c.command_auth);
  readOnlinePlanning(r, root, &c.online_planning);
  r.rejectUnknownKeys();
  r.finish();
  return c;
}

}  // namespace jump::fsm
