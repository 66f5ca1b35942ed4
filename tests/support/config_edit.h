#pragma once
// For the tests that a config loader refuses a misspelt key or a non-number, naming it: a shipped config file
// with one piece of its text replaced, written to the test's temporary folder and given to a loader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace jump::test {

// The text of `path`; throws std::runtime_error when it cannot be read.
inline std::string fileText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The message of what `load(edited path)` throws after the first `from` in `shipped` is replaced by `to`; ""
// when it loads, "fixture: ..." when `from` is not in the file. The edited file, "<pid>_edited_<name>", is
// removed again (tests of one program run in parallel processes).
template <class Load>
std::string refusalAfterEdit(const std::string& shipped, const std::string& from, const std::string& to, Load load) {
  std::string text = fileText(shipped);
  const size_t at = text.find(from);
  if (at == std::string::npos) return "fixture: no '" + from + "' in " + shipped;
  text.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_edited_" +
                           shipped.substr(shipped.find_last_of('/') + 1);
  std::ofstream(path) << text;
  std::string what;
  try {
    load(path);
  } catch (const std::exception& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

// {from, to, expected}: `shipped` with `from` replaced by `to` is refused naming `expected` and the file.
using Refusal = std::array<std::string, 3>;

template <class Load>
void expectRefusals(const std::string& shipped, Load load, const std::vector<Refusal>& cases) {
  const std::string file = "_edited_" + shipped.substr(shipped.find_last_of('/') + 1);
  for (const auto& [from, to, expected] : cases) {
    const std::string what = refusalAfterEdit(shipped, from, to, load);
    EXPECT_NE(what.find(expected), std::string::npos) << from << " -> " << to << ": " << what;
    EXPECT_NE(what.find(file), std::string::npos) << "the file is not named: " << what;
  }
}

}  // namespace jump::test
