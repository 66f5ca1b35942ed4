#include "jump_cli/cli.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <iostream>

#include "jump/version.h"

namespace jump::cli {
namespace {

constexpr const char* kFooter =
    "Exit status: 0 ok, 1 runtime failure, 2 bad usage (flag, number, name), 3 refused or no feasible plan.";

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Digits from `i`; returns how many.
size_t digits(const std::string& s, size_t* i) {
  const size_t from = *i;
  while (*i < s.size() && std::isdigit(static_cast<unsigned char>(s[*i]))) ++*i;
  return *i - from;
}

CLI::Validator numberCheck(std::string (*check)(const std::string&)) {
  // No description: the help keeps CLI11's FLOAT / INT / UINT.
  return CLI::Validator([check](std::string& value) { return check(value); }, "");
}

void attachNumberChecks(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (startsWith(type, "FLOAT")) opt->check(numberCheck(&checkReal));
    else if (startsWith(type, "UINT")) opt->check(numberCheck(&checkUnsigned));
    else if (startsWith(type, "INT")) opt->check(numberCheck(&checkInteger));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) attachNumberChecks(*sub);
}

void prepare(CLI::App& app) {
  if (app.get_option_no_throw("--version") != nullptr) return;  // prepared before
  app.set_version_flag("--version", versionText(app.get_name()), "print the version and exit");
  if (app.get_footer().empty()) app.footer(kFooter);
  attachNumberChecks(app);
}

int report(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) {  // --help, --help-all, --version
    app.exit(e);
    return kExitOk;
  }
  std::string what = e.what();
  // CLI11 reports a missing sub-command before an argument it did not understand: name that one too.
  const std::vector<std::string> rest = app.remaining(true);
  if (!rest.empty() && what.find(rest.front()) == std::string::npos) what += " (not understood: " + joinNames(rest) + ")";
  std::cerr << app.get_name() << ": " << what << "\n" << app.get_name() << " --help lists the options\n";
  return kExitUsage;
}

}  // namespace

std::string versionText(const std::string& program) {
  return program + " " + JUMP_VERSION + " (quadruped_jumping)";
}

int parse(CLI::App& app, int argc, const char* const* argv) {
  prepare(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return report(app, e);
  }
  return -1;
}

int parse(CLI::App& app, std::vector<std::string> args) {
  prepare(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes the vector in reverse order
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return report(app, e);
  }
  return -1;
}

void addRenamedOption(CLI::App& app, const std::string& old_name, const std::string& new_name) {
  const std::string message = old_name + " was renamed " + new_name;
  app.add_option_function<std::string>(
         old_name, [message](const std::string&) { throw CLI::ValidationError(message); }, message)
      ->expected(0, 1)
      ->group("");  // hidden from --help
}

std::string checkReal(const std::string& text) {
  if (text.empty()) return "expected a number, got an empty value";
  const std::string l = lower(text);
  for (const char* word : {"nan", "inf", "infinity"})
    if (l == word || l == std::string("+") + word || l == std::string("-") + word)
      return "'" + text + "' is not a finite number";
  size_t i = 0;
  if (text[i] == '+' || text[i] == '-') ++i;
  size_t mantissa = digits(text, &i);
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits(text, &i);
  }
  bool ok = mantissa > 0;
  if (ok && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    ok = digits(text, &i) > 0;
  }
  if (!ok || i != text.size()) return "'" + text + "' is not a number";
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(v)) return "'" + text + "' is out of range";
  return "";
}

std::string checkInteger(const std::string& text) {
  size_t i = 0;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) ++i;
  if (digits(text, &i) == 0 || i != text.size()) return "'" + text + "' is not an integer";
  return "";
}

std::string checkUnsigned(const std::string& text) {
  size_t i = 0;
  if (!text.empty() && text[0] == '+') ++i;
  if (digits(text, &i) == 0 || i != text.size()) {
    if (checkInteger(text).empty()) return "'" + text + "' must not be negative";
    return "'" + text + "' is not a non-negative integer";
  }
  return "";
}

double parseReal(const std::string& text, const std::string& what) {
  const std::string why = checkReal(text);
  if (!why.empty()) throw UsageError(what + ": " + why);
  return std::strtod(text.c_str(), nullptr);
}

namespace {
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
CLI::Validator bounded(double lo, bool lo_open, double hi, const std::string& desc) {
  return CLI::Validator(
      [lo, lo_open, hi](std::string& value) -> std::string {
        const std::string why = checkReal(value);
        if (!why.empty()) return why;
        const double v = std::strtod(value.c_str(), nullptr);
        if (lo_open ? !(v > lo) : !(v >= lo)) return value + (lo_open ? " is not above " : " is below ") + number(lo);
        if (!(v <= hi)) return value + " is above " + number(hi);
        return "";
      },
      desc);
}
}  // namespace

CLI::Validator range(double lo, double hi) {
  return bounded(lo, false, hi, "in [" + number(lo) + ", " + number(hi) + "]");
}
CLI::Validator positive() { return bounded(0, true, std::numeric_limits<double>::max(), "> 0"); }
CLI::Validator nonNegative() { return bounded(0, false, std::numeric_limits<double>::max(), ">= 0"); }

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

CLI::Validator oneOf(const std::vector<std::string>& names, const std::string& what) {
  std::string desc = "{";
  for (const auto& n : names) desc += (desc.size() > 1 ? "," : "") + n;
  desc += "}";
  return CLI::Validator(
      [names, what](std::string& value) -> std::string {
        if (std::find(names.begin(), names.end(), value) != names.end()) return "";
        return "unknown " + what + " '" + value + "' (known: " + joinNames(names) + ")";
      },
      desc);
}

}  // namespace jump::cli
