#pragma once
// Linked into every test executable that runs MuJoCo (tests/sim, tests/fsm's MuJoCo test): a GoogleTest listener
// fails each test during which any MuJoCo plant of the process recorded a warning (jump::sim::mujocoWarningTotal),
// and names the warnings. A test that raises warnings on purpose declares them with ExpectedMujocoWarnings.

namespace jump::testing_support {

// Warnings raised while one is alive are expected: the listener does not count them.
class ExpectedMujocoWarnings {
 public:
  ExpectedMujocoWarnings();
  ~ExpectedMujocoWarnings();
  ExpectedMujocoWarnings(const ExpectedMujocoWarnings&) = delete;
  ExpectedMujocoWarnings& operator=(const ExpectedMujocoWarnings&) = delete;
  long raised() const;  // warnings raised since construction

 private:
  long start_;
};

}  // namespace jump::testing_support
