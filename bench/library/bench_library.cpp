// Pre-motion library: select latency (median and p99 over random tasks) at 1k and 100k entries, and the
// start-up load-and-verify time of a 1000-entry library directory (synthetic entries, realistic file sizes).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <unistd.h>

#include "jump/trajectory_library.h"

namespace {
using namespace jump;

// A task of the library's kind: family i % 9, distance/rotation in the shipped specs' ranges, and for
// front jumps a ground obstacle, a window or a desk part of the time.
JumpTask randomTask(std::mt19937_64& rng, int family) {
  std::uniform_real_distribution<double> u(0, 1);
  JumpTask t = defaultTask(static_cast<JumpFamily>(family));
  switch (t.family) {
    case JumpFamily::kFrontJump: t.distance = 0.2 + 0.8 * u(rng); break;
    case JumpFamily::kRearJump: t.distance = -0.15 - 0.45 * u(rng); break;
    case JumpFamily::kLeftJump: case JumpFamily::kLeftFlip: t.distance = 0.1 + 0.5 * u(rng); break;
    case JumpFamily::kRightJump: case JumpFamily::kRightFlip: t.distance = -0.1 - 0.5 * u(rng); break;
    case JumpFamily::kYawSpin: t.rotation = (u(rng) < 0.5 ? -1 : 1) * (0.785 + 3.9 * u(rng)); break;
    case JumpFamily::kBackFlip: t.distance = -0.4 + 0.6 * u(rng); break;
    case JumpFamily::kFrontFlip: t.distance = 0.5 * u(rng); break;
    default: break;
  }
  if (t.family == JumpFamily::kFrontJump) {
    const double r = u(rng);
    const double c = 0.42 * t.distance, w = 0.04 + 0.06 * u(rng), h = 0.05 + 0.3 * u(rng);
    if (r < 0.4) t.addObstacle(Obstacle{Obstacle::Kind::kGround, c - w / 2, c + w / 2, h});
    if (r >= 0.4 && r < 0.6) {
      t.addObstacle(Obstacle{Obstacle::Kind::kGround, c - w / 2, c + w / 2, h});
      t.addObstacle(Obstacle{Obstacle::Kind::kAerial, c - w / 2, c + w / 2, h + 0.45});
    }
    if (r >= 0.6 && r < 0.8) {
      t.landing_height = 0.1 + 0.2 * u(rng);
      t.landing_surface_start = t.distance - 0.25;
    }
  }
  return t;
}

// `frames` frames at 200 Hz with a valid header (what readTrajectory checks): four feet pushing over the first
// 45 % of the frames, flight to the planned touchdown at 80 %, landing after it. Joint angles sweep slowly.
Trajectory tinyTrajectory(int frames) {
  Trajectory tr;
  tr.info.frame_rate_hz = 200.0;
  const double dt = 1.0 / tr.info.frame_rate_hz;
  tr.info.takeoff_time = std::floor(0.45 * (frames - 1)) * dt;
  tr.info.touchdown_time = std::floor(0.8 * (frames - 1)) * dt;
  for (int i = 0; i < frames; ++i) {
    TrajectoryFrame f;
    f.t = i * dt;
    const bool flight = f.t > tr.info.takeoff_time && f.t < tr.info.touchdown_time;
    f.phase = f.t <= tr.info.takeoff_time ? JumpPhase::kFourFeet : flight ? JumpPhase::kFlight : JumpPhase::kLanding;
    f.contact.fill(flight ? 0 : 1);
    f.q.fill(0.001 * i);
    tr.frames.push_back(f);
  }
  return tr;
}

LibraryEntry entryFor(const std::string& id, const JumpTask& t, double energy) {
  LibraryEntry e;
  e.id = id;
  e.task = t;
  e.file = id + ".traj";
  e.feasible = true;
  e.optimal_energy_cost = energy;
  e.optimal_design.assign(12, 0.1);
  e.solver = "synthetic";
  return e;
}

TrajectoryLibrary syntheticLibrary(long n, int frames) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> energy(10, 80);
  std::vector<LibraryEntry> entries;
  std::vector<Trajectory> trajectories;
  const Trajectory tr = tinyTrajectory(frames);
  for (long i = 0; i < n; ++i) {
    entries.push_back(entryFor("e" + std::to_string(i), randomTask(rng, static_cast<int>(i % kNumFamilies)), energy(rng)));
    trajectories.push_back(tr);
  }
  return TrajectoryLibrary::fromEntries(std::move(entries), std::move(trajectories));
}

// Per-call latency over 4096 random queries per round; median and p99 reported as counters (ns, including
// about 20 ns of clock reads).
void BM_Select(benchmark::State& state) {
  const long n = state.range(0);
  const TrajectoryLibrary lib = syntheticLibrary(n, 1);
  std::mt19937_64 rng(7);
  std::vector<JumpTask> queries;
  for (int i = 0; i < 4096; ++i) queries.push_back(randomTask(rng, i % kNumFamilies));
  SelectorOptions opt;
  std::vector<double> ns;
  ns.reserve(1 << 22);
  long found = 0, calls = 0;
  for (auto _ : state) {
    for (const JumpTask& q : queries) {
      const auto t0 = std::chrono::steady_clock::now();
      const Selection s = lib.select(q, opt);
      const auto t1 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(s);
      found += s.ok;
      ++calls;
      if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    }
  }
  std::sort(ns.begin(), ns.end());
  state.counters["median_ns"] = ns[ns.size() / 2];
  state.counters["p99_ns"] = ns[ns.size() * 99 / 100];
  state.counters["found_pct"] = 100.0 * found / std::max(1L, calls);
  state.SetItemsProcessed(calls);
}
BENCHMARK(BM_Select)->Arg(1000)->Arg(100000)->ArgName("entries")->Unit(benchmark::kMicrosecond);

// Start-up: read index.yaml and every trajectory (CRC verified) of a 1000-entry library on disk; files
// of 180 frames (about 0.9 s at 200 Hz, 95 kB each), like planned jumps.
void BM_LoadAndVerify(benchmark::State& state) {
  const long n = state.range(0);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("jump_bench_library_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::mt19937_64 rng(42);
    LibraryIndex idx;
    idx.robot = "mini_cheetah";
    const Trajectory tr = tinyTrajectory(180);
    for (long i = 0; i < n; ++i) {
      idx.entries.push_back(entryFor("e" + std::to_string(i), randomTask(rng, static_cast<int>(i % kNumFamilies)), 10 + i));
      writeTrajectory((dir / idx.entries.back().file).string(), tr);
    }
    writeLibraryIndex((dir / "index.yaml").string(), idx);
  }
  size_t loaded = 0;
  for (auto _ : state) {
    IndexLoadReport report;
    const TrajectoryLibrary lib = TrajectoryLibrary::load(dir.string(), &report);
    loaded = lib.size();
    if (!report.errors.empty()) {
      state.SkipWithError(report.errors.front().c_str());
      break;
    }
    if (loaded != static_cast<size_t>(n)) {
      state.SkipWithError("the library did not load every entry");
      break;
    }
  }
  state.counters["entries"] = static_cast<double>(loaded);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_LoadAndVerify)->Arg(1000)->ArgName("entries")->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
