// The study runner and its tables, on analytic problems: reproducible whatever the worker count, every
// solver gets a row (AGS as not applicable), statistics as documented, suites validated as a whole.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "../support/config_edit.h"
#include "analytic_problems.h"
#include "jump/types.h"
#include "jump_planner/nlopt_optimizer.h"
#include "jump_planner/study_report.h"
#include "jump_planner/study_runner.h"
#include "jump_planner/study_suite.h"

namespace jump::planner {
namespace {

StudyPlan smallPlan(int workers) {
  StudyPlan plan;
  StudyTask a{"sphere12", defaultTask(JumpFamily::kFrontJump)};
  StudyTask b{"sphere4", defaultTask(JumpFamily::kBackFlip)};
  plan.tasks = {a, b};
  plan.arms = crossArms({"nlopt_crs2_lm", "nlopt_isres", "nlopt_ags"}, {"priority"});
  plan.seeds = 3;
  plan.first_seed = 5;
  plan.budget = 600;
  plan.workers = workers;
  return plan;
}

std::unique_ptr<Problem> sphereFor(const StudyTask& task, const std::string&) {
  return std::make_unique<testing::ConstrainedSphere>(task.name == "sphere12" ? 12 : 4);
}

TEST(StudyRunner, SameResultsWhateverTheWorkerCount) {
  const auto serial = runStudy(smallPlan(1), sphereFor, makeNloptOptimizer);
  const auto parallel = runStudy(smallPlan(2), sphereFor, makeNloptOptimizer);
  ASSERT_EQ(serial.size(), 2u * 3u * 3u);
  ASSERT_EQ(serial.size(), parallel.size());
  for (size_t i = 0; i < serial.size(); ++i) {
    EXPECT_EQ(serial[i].task, parallel[i].task);
    EXPECT_EQ(serial[i].solver, parallel[i].solver);
    EXPECT_EQ(serial[i].seed, parallel[i].seed);
    EXPECT_EQ(serial[i].result.best_x, parallel[i].result.best_x) << serial[i].solver << " " << serial[i].seed;
    EXPECT_EQ(serial[i].result.evaluations, parallel[i].result.evaluations);
  }
  // Order: seed, task, arm; seeds first_seed.. for every arm.
  EXPECT_EQ(serial[0].task, "sphere12");
  EXPECT_EQ(serial[0].solver, "nlopt_crs2_lm");
  EXPECT_EQ(serial[0].seed, 5u);
  EXPECT_EQ(serial[1].solver, "nlopt_isres");
  EXPECT_EQ(serial[3].task, "sphere4");
  EXPECT_EQ(serial[3].seed, 5u);
  EXPECT_EQ(serial[6].seed, 6u);
  EXPECT_EQ(serial[17].seed, 7u);
}

TEST(StudyRunner, AgsIsARowNotApplicableOnTwelveDimensionsOnly) {
  const auto runs = runStudy(smallPlan(2), sphereFor, makeNloptOptimizer);
  const auto arms = summarizeStudy(runs);
  ASSERT_EQ(arms.size(), 6u);
  int ags_rows = 0;
  for (const auto& a : arms) {
    EXPECT_EQ(a.runs, 3);
    if (a.solver != "nlopt_ags") {
      EXPECT_FALSE(a.not_applicable);
      EXPECT_EQ(a.feasible_runs, 3) << a.solver << " on " << a.task;
      continue;
    }
    ++ags_rows;
    EXPECT_EQ(a.not_applicable, a.task == "sphere12");
    if (a.not_applicable) {
      EXPECT_NE(a.note.find("at most 10"), std::string::npos) << a.note;
    }
  }
  EXPECT_EQ(ags_rows, 2);
  const std::string md = studyMarkdown(arms, StudyReportHeader{"t", "cmd", describeMachine(), 600, 3, 2, 1.0});
  EXPECT_NE(md.find("| nlopt_ags | priority | n/a"), std::string::npos) << md;
  EXPECT_NE(md.find("## sphere4 (back_flip, 4-D design)"), std::string::npos) << md;
  EXPECT_NE(md.find("## sphere12 (front_jump, 12-D design)"), std::string::npos);
}

TEST(StudyRunner, ArmsParseAndCross) {
  const auto a = parseArm("lshade:flat", "priority");
  EXPECT_EQ(a.solver, "lshade");
  EXPECT_EQ(a.mode, "flat");
  EXPECT_EQ(parseArm("nlopt_isres", "deb").mode, "deb");
  const auto arms = crossArms({"x", "y"}, {"priority", "deb"});
  ASSERT_EQ(arms.size(), 4u);
  EXPECT_EQ(arms[1].solver, "x");
  EXPECT_EQ(arms[1].mode, "deb");
  EXPECT_EQ(arms[2].solver, "y");
}

TEST(StudyRunner, RejectsUnknownSolverBeforeRunning) {
  auto plan = smallPlan(1);
  plan.arms.push_back({"no_such_solver", "priority"});
  int problems_built = 0;
  auto counting = [&](const StudyTask& t, const std::string& m) {
    ++problems_built;
    return sphereFor(t, m);
  };
  EXPECT_THROW(runStudy(plan, counting, makeNloptOptimizer), std::invalid_argument);
  EXPECT_EQ(problems_built, 0);
}

TEST(StudyRunner, ARunThatThrowsIsRecordedAndTheStudyGoesOn) {
  class Throwing final : public Problem {
   public:
    int dimension() const override { return 2; }
    const std::vector<double>& lowerBounds() const override { return lo_; }
    const std::vector<double>& upperBounds() const override { return hi_; }
    Evaluation evaluate(const double*) const override { throw std::runtime_error("rollout exploded"); }
    std::string name() const override { return "throwing"; }

   private:
    std::vector<double> lo_{0, 0}, hi_{1, 1};
  };
  auto plan = smallPlan(1);
  plan.arms = {{"nlopt_crs2_lm", "priority"}};
  plan.seeds = 1;
  const auto runs = runStudy(
      plan,
      [](const StudyTask& t, const std::string& m) -> std::unique_ptr<Problem> {
        if (t.name == "sphere12") return std::make_unique<Throwing>();
        return sphereFor(t, m);
      },
      makeNloptOptimizer);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_NE(runs[0].result.stop_reason.find("rollout exploded"), std::string::npos) << runs[0].result.stop_reason;
  EXPECT_TRUE(runs[1].result.best.feasible);
}

// The final check is applied to every improvement of the best-so-far until it passes: its first pass is
// the first history point that satisfies it, and the best design is checked at the end.
TEST(StudyRunner, FinalCheckWatchesTheBestSoFar) {
  auto plan = smallPlan(2);
  plan.arms = crossArms({"nlopt_crs2_lm", "nlopt_isres"}, {"priority"});
  plan.budget = 2000;
  std::atomic<int> calls{0};
  StudyFinalCheck check = [&](const Problem& p, const double* x, double* energy) -> std::optional<bool> {
    ++calls;
    const Evaluation e = p.evaluate(x);
    *energy = e.energy;
    return e.feasible && e.fitness < 0.3;
  };
  const auto runs = runStudy(plan, sphereFor, makeNloptOptimizer, {}, check);
  int passed = 0;
  for (const auto& r : runs) {
    ASSERT_NE(r.final_feasible, -1);
    EXPECT_EQ(r.final_feasible == 1, r.result.best.fitness < 0.3) << r.solver;
    long expected = -1;
    for (const auto& h : r.result.history)
      if (h.best_fitness < 0.3) {
        expected = h.evaluations;
        break;
      }
    EXPECT_EQ(r.evals_to_first_final_feasible, expected) << r.task << " " << r.solver << " " << r.seed;
    passed += r.final_feasible == 1;
    if (r.final_feasible == 1) {
      EXPECT_DOUBLE_EQ(r.final_energy_j, r.result.best.energy);
    }
  }
  EXPECT_GT(passed, 0);
  EXPECT_GT(calls.load(), static_cast<int>(runs.size()));
  // The summary's headline feasibility is the final check's.
  for (const auto& a : summarizeStudy(runs)) EXPECT_EQ(a.final_checked_runs, a.runs);
}

StudyRun fakeRun(uint64_t seed, bool feasible, double energy, long first_feasible) {
  StudyRun r;
  r.task = "t";
  r.family = "front_jump";
  r.solver = "s";
  r.mode = "priority";
  r.seed = seed;
  r.result.best_x = {0.0};
  r.result.best.feasible = feasible;
  r.result.best.energy = energy;
  r.result.best.fitness = feasible ? energy : 1e6;
  r.result.evaluations = 1000;
  r.result.evaluations_to_first_feasible = first_feasible;
  r.result.seconds_to_first_feasible = first_feasible < 0 ? -1 : first_feasible * 1e-3;
  r.result.stop_reason = "budget, with a comma";
  return r;
}

TEST(StudyReport, StatisticsFollowTheDocumentedDefinitions) {
  // 3 of 4 feasible: energies 30, 10, 20; first feasible 100, 300, 200, never.
  std::vector<StudyRun> runs = {fakeRun(1, true, 30, 100), fakeRun(2, true, 10, 300), fakeRun(3, false, 0, -1),
                                fakeRun(4, true, 20, 200)};
  auto arms = summarizeStudy(runs);
  ASSERT_EQ(arms.size(), 1u);
  EXPECT_EQ(arms[0].feasible_runs, 3);
  EXPECT_DOUBLE_EQ(arms[0].feasibilityRate(), 0.75);
  EXPECT_DOUBLE_EQ(arms[0].best_energy, 10);
  EXPECT_DOUBLE_EQ(arms[0].median_energy, 20);
  EXPECT_DOUBLE_EQ(arms[0].median_evals_to_first_feasible, 250);  // of 100, 200, 300, inf
  EXPECT_NEAR(arms[0].median_seconds_to_first_feasible, 0.25, 1e-12);

  // 1 of 4 feasible: the median time to first feasible is "never".
  runs = {fakeRun(1, true, 30, 100), fakeRun(2, false, 0, -1), fakeRun(3, false, 0, -1), fakeRun(4, false, 0, -1)};
  arms = summarizeStudy(runs);
  EXPECT_TRUE(std::isinf(arms[0].median_evals_to_first_feasible));
  EXPECT_DOUBLE_EQ(arms[0].median_energy, 30);
  const std::string md = studyMarkdown(arms, StudyReportHeader{"t", "cmd", "m", 1000, 4, 1, 1});
  EXPECT_NE(md.find("| s | priority | 1/4 | 30.00 | 30.00 | never |"), std::string::npos) << md;
}

TEST(StudyReport, ATaskHasOneTableWhateverOrderItsRunsFinishedIn) {
  // Parallel workers and resumed studies append runs out of order: task b's first arm lands between a's arms.
  auto run = [](const std::string& task, const std::string& solver, uint64_t seed) {
    StudyRun r = fakeRun(seed, true, 10, 100);
    r.task = task;
    r.solver = solver;
    return r;
  };
  const std::vector<StudyRun> runs = {run("a", "s1", 1), run("b", "s1", 1), run("a", "s2", 1),
                                      run("b", "s2", 1), run("a", "s1", 2), run("b", "s1", 2)};
  const auto arms = summarizeStudy(runs);
  ASSERT_EQ(arms.size(), 4u);
  EXPECT_EQ(arms[0].task + arms[0].solver + arms[1].task + arms[1].solver, "as1as2");
  EXPECT_EQ(arms[2].task + arms[2].solver + arms[3].task + arms[3].solver, "bs1bs2");
  EXPECT_EQ(arms[0].runs, 2);
  const std::string md = studyMarkdown(arms, StudyReportHeader{"t", "cmd", "m", 1000, 2, 1, 1});
  size_t headers_a = 0;
  for (size_t p = md.find("\n## a ("); p != std::string::npos; p = md.find("\n## a (", p + 1)) ++headers_a;
  EXPECT_EQ(headers_a, 1u) << md;
}

TEST(StudyReport, CsvHasOneQuotedLinePerRun) {
  const std::vector<StudyRun> runs = {fakeRun(1, true, 12.5, 40), fakeRun(2, false, 0, -1)};
  const std::string csv = runsCsv(runs);
  EXPECT_EQ(csv.rfind(runsCsvHeader(), 0), 0u);
  EXPECT_NE(csv.find("t,front_jump,s,priority,1,1,12.5,12.500000,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",\"budget, with a comma\"\n"), std::string::npos) << csv;
  size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 3u);
}

TEST(StudyReport, RunsCsvReadsBackToTheSameTables) {
  const auto runs = runStudy(smallPlan(2), sphereFor, makeNloptOptimizer);
  const auto back = readRunsCsv(runsCsv(runs));
  ASSERT_EQ(back.size(), runs.size());
  EXPECT_EQ(runsCsv(back), runsCsv(runs));
  const auto a = summarizeStudy(runs), b = summarizeStudy(back);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {  // timings are rounded in the CSV; the rest must agree
    EXPECT_EQ(a[i].task, b[i].task);
    EXPECT_EQ(a[i].solver, b[i].solver);
    EXPECT_EQ(a[i].dimension, b[i].dimension);
    EXPECT_EQ(a[i].feasible_runs, b[i].feasible_runs);
    EXPECT_EQ(a[i].not_applicable, b[i].not_applicable);
    if (!a[i].not_applicable) {
      EXPECT_EQ(a[i].median_evals_to_first_feasible, b[i].median_evals_to_first_feasible);
    }
    if (a[i].feasible_runs) {
      EXPECT_NEAR(a[i].best_energy, b[i].best_energy, 1e-6);
    }
  }
  EXPECT_THROW(readRunsCsv(runsCsvHeader() + "a,b,c\n"), std::invalid_argument);
  EXPECT_THROW(readRunsCsv("task,seed\n"), std::invalid_argument);
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(StudySuite, LoadsTasksWithFamilyDefaultsAndObstacles) {
  const auto path = writeTemp("suite_ok.yaml", R"(
name: demo
defaults: {solvers: [lshade, nlopt_isres], modes: [priority, deb], seeds: 3, budget: 5000}
tasks:
  - {name: back_flip, family: back_flip}
  - {preset: desk_27cm}
  - name: over_box
    family: front_jump
    distance: 0.6
    obstacles: [{kind: ground, start: 0.2, end: 0.3, height: 0.1}]
)");
  const auto suite = loadStudySuite(path);
  EXPECT_EQ(suite.name, "demo");
  ASSERT_EQ(suite.tasks.size(), 3u);
  EXPECT_EQ(suite.tasks[0].task.family, JumpFamily::kBackFlip);
  EXPECT_DOUBLE_EQ(suite.tasks[0].task.rotation, -2 * M_PI);  // the family's default sign
  EXPECT_EQ(suite.tasks[1].name, "desk_27cm");                 // a preset is named after itself
  EXPECT_GT(suite.tasks[1].task.landing_height, 0.2);
  EXPECT_DOUBLE_EQ(suite.tasks[2].task.distance, 0.6);
  ASSERT_EQ(suite.tasks[2].task.num_obstacles, 1);
  EXPECT_DOUBLE_EQ(suite.tasks[2].task.obstacles[0].height, 0.1);
  EXPECT_EQ(suite.defaults.seeds, 3);
  EXPECT_EQ(suite.defaults.budget, 5000);
  EXPECT_EQ(suite.defaults.modes.size(), 2u);
}

TEST(StudySuite, ReportsEveryProblemAtOnce) {
  const auto path = writeTemp("suite_bad.yaml", R"(
defaults: {seeds: 0}
tasks:
  - {name: a, family: moon_jump}
  - {family: front_jump}
  - {name: a, family: back_flip, obstacles: [{kind: floating, start: 0.1}]}
  - {preset: moon_landing}
)");
  try {
    loadStudySuite(path);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const char* expected : {"seeds", "moon_jump", "missing field 'tasks[1].name'", "duplicate name 'a'", "floating",
                                 "missing field 'tasks[2].obstacles[0].end'", "unknown preset 'moon_landing'"})
      EXPECT_NE(msg.find(expected), std::string::npos) << expected << " not in: " << msg;
  }
}

TEST(StudySuite, TierOrderVariantReordersTheTiersOfOneArm) {
  const auto path = writeTemp("suite_tiers.yaml", R"(
tier_orders:
  paper: [contact_force, friction_cone, joint_angle, joint_speed, joint_torque, joint_height, obstacle, leg_clearance, validity]
tasks:
  - {name: bf, family: back_flip}
)");
  const auto suite = loadStudySuite(path);
  PlannerConfig base;
  base.tiers = {ConstraintGroup::kObstacle,    ConstraintGroup::kJointHeight, ConstraintGroup::kJointTorque,
                ConstraintGroup::kJointSpeed,  ConstraintGroup::kJointAngle,  ConstraintGroup::kFrictionCone,
                ConstraintGroup::kContactForce, ConstraintGroup::kLegClearance, ConstraintGroup::kValidity};
  const PlannerConfig same = configForMode(base, suite, "priority");
  EXPECT_EQ(same.tiers, base.tiers);
  const PlannerConfig paper = configForMode(base, suite, "priority@paper");
  EXPECT_EQ(paper.tiers[0], ConstraintGroup::kContactForce);  // lowest priority in the paper's order
  EXPECT_EQ(paper.tier_of[static_cast<int>(ConstraintGroup::kObstacle)], 6);
  EXPECT_EQ(paper.tier_of[static_cast<int>(ConstraintGroup::kLegClearance)], 7);
  EXPECT_EQ(paper.tier_of[static_cast<int>(ConstraintGroup::kValidity)], 8);
  EXPECT_THROW(configForMode(base, suite, "priority@nope"), std::invalid_argument);
  EXPECT_EQ(splitModeVariant("feasibility_rules@paper").first, "feasibility_rules");

  const auto bad = writeTemp("suite_tiers_bad.yaml", R"(
tier_orders:
  short: [contact_force]
  twice: [contact_force, contact_force, joint_angle, joint_speed, joint_torque, joint_height, obstacle, leg_clearance, validity]
  typo: [contact_forces, friction_cone, joint_angle, joint_speed, joint_torque, joint_height, obstacle, leg_clearance, validity]
tasks:
  - {name: bf, family: back_flip}
)");
  try {
    loadStudySuite(bad);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const char* expected : {"tier_orders.short", "listed twice", "unknown group 'contact_forces'"})
      EXPECT_NE(msg.find(expected), std::string::npos) << expected << " not in: " << msg;
  }
}

TEST(StudySuite, AMisspeltKeyIsRefusedByItsPath) {
  jump::test::expectRefusals(studySuitePath("quick"), loadStudySuite, {
      {"  seeds: 1", "  seed: 1", "unknown key defaults.seed"},
      {"description:", "descripton:", "unknown key descripton"},
      {"{name: back_flip, family: back_flip}", "{name: back_flip, family: back_flip, distanse: 0.1}",
       "unknown key tasks[1].distanse"}});
}

TEST(StudySuite, ANonNumberIsRefusedNeverZero) {
  jump::test::expectRefusals(studySuitePath("quick"), loadStudySuite, {
      {"  budget: 1500", "  budget: lots", "defaults.budget is not an integer"},
      {"  seeds: 1", "  seeds: 1.5", "defaults.seeds is not an integer"},
      {"distance: 0.4}", "distance: 0.4m}", "tasks[0].distance is not a number"}});
}

TEST(StudySuite, ShippedSuitesLoad) {
  for (const char* name : {"quick", "full"}) {
    const auto suite = loadStudySuite(studySuitePath(name));
    EXPECT_FALSE(suite.tasks.empty()) << name;
  }
}

}  // namespace
}  // namespace jump::planner
