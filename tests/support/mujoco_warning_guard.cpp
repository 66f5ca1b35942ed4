#include "mujoco_warning_guard.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "jump_sim/mujoco_plant.h"

namespace jump::testing_support {
namespace {

std::atomic<long> g_expected{0};

class MujocoWarningListener : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override {
    total_at_start_ = sim::mujocoWarningTotal();
    texts_at_start_ = sim::mujocoWarningTexts().size();
    g_expected = 0;
  }
  // Runs before the result printer's OnTestEnd (listeners end in reverse order), while the test is current:
  // the failure counts for this test.
  void OnTestEnd(const ::testing::TestInfo&) override {
    const long unexpected = sim::mujocoWarningTotal() - total_at_start_ - g_expected.load();
    if (unexpected <= 0) return;
    const std::vector<std::string> texts = sim::mujocoWarningTexts();
    std::string list;
    for (size_t i = texts_at_start_; i < texts.size(); ++i) list += "\n  " + texts[i];
    if (list.empty()) {  // texts are kept once each, and at most kMaxWarningTexts of them
      list = "\n  (no new text; the process's so far:)";
      for (const std::string& t : texts) list += "\n  " + t;
    }
    ADD_FAILURE() << unexpected << " MuJoCo warning(s) raised during this test:" << list;
  }
  long total_at_start_ = 0;
  size_t texts_at_start_ = 0;
};

const bool kInstalled = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new MujocoWarningListener);
  return true;
}();

}  // namespace

ExpectedMujocoWarnings::ExpectedMujocoWarnings() : start_(sim::mujocoWarningTotal()) {}
ExpectedMujocoWarnings::~ExpectedMujocoWarnings() { g_expected += raised(); }
long ExpectedMujocoWarnings::raised() const { return sim::mujocoWarningTotal() - start_; }

}  // namespace jump::testing_support
