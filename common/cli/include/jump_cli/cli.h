#pragma once
// What every program of the project does the same way on its command line (README "Command line"):
//   - one exit-code table (ExitCode below);
//   - parsing with CLI11 through parse(): CLI11's own exit codes (105, 106, 109, ...) never leave a program,
//     --help and --version exit 0, every parse error exits 2 with the message on stderr;
//   - strict numbers: parse() checks every numeric option (decimal only, no trailing text, finite, integers
//     without a fraction, unsigned without a sign) before CLI11 converts it;
//   - --version from the CMake project version (jump/version.h);
//   - old flag spellings refused with the new name (addRenamedOption).
#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace jump::cli {

enum ExitCode : int {
  kExitOk = 0,       // done, accepted, condition met
  kExitFailure = 1,  // runtime failure: a file that cannot be read or written, no answer, a run that threw
  kExitUsage = 2,    // bad usage: unknown flag, bad number, unknown mode, family, preset or task, bad combination
  kExitRefused = 3,  // no feasible plan, or refused: the selector, the controller, a failed certification
};

// A bad command line found after parsing (contradictory flags, an unknown name, an invalid task): the program
// prints "<program>: <what>" and exits kExitUsage.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// "<program> <version> (quadruped_jumping)".
std::string versionText(const std::string& program);

// Parses the command line of `app` (and its subcommands) the project's way: adds --version, the exit-code
// footer and the strict number checks, then parses. Returns -1 when the program goes on, else the exit code
// to return at once: 0 after --help or --version (printed on stdout), kExitUsage after a parse error (printed
// on stderr with the program's name).
int parse(CLI::App& app, int argc, const char* const* argv);
int parse(CLI::App& app, std::vector<std::string> args);  // args without the program name, in order

// Adds a hidden option `old_name` (taking a value or not) that refuses the old spelling with the new one:
// "--jobs was renamed --threads". For flags renamed for "one name per concept"; a script with the old
// spelling fails loudly instead of doing something else.
void addRenamedOption(CLI::App& app, const std::string& old_name, const std::string& new_name);

// The strict number checks parse() attaches (by the option's type: FLOAT, INT, UINT); exposed for tests and
// for text that is parsed outside CLI11. Each returns "" when `text` is acceptable, else the reason.
std::string checkReal(const std::string& text);      // decimal, finite: no nan, inf, hex or trailing text
std::string checkInteger(const std::string& text);   // optional sign, digits
std::string checkUnsigned(const std::string& text);  // digits only
// Parses a finite real strictly; throws UsageError("<what>: <reason>").
double parseReal(const std::string& text, const std::string& what);

// Strict numbers with bounds (use these, not CLI::Range / PositiveNumber / NonNegativeNumber, whose message for
// a non-number is a range): the text must pass checkReal, then lie in the bounds.
CLI::Validator range(double lo, double hi);
CLI::Validator positive();     // > 0
CLI::Validator nonNegative();  // >= 0

// A validator accepting exactly one of `names` (case and spelling as given): the message lists them.
CLI::Validator oneOf(const std::vector<std::string>& names, const std::string& what);

// "a, b, c".
std::string joinNames(const std::vector<std::string>& names);

}  // namespace jump::cli
