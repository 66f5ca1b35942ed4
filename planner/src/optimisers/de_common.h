#pragma once
// Population helpers shared by the DE variants (de_classic.cpp, de_sade.cpp, de_lshade.cpp).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "optimisers/optimizer_support.h"

namespace jump::planner {

struct Population {
  int D = 0;
  std::vector<double> x;     // NP x D, row-major
  std::vector<Evaluation> f;
  int size() const { return D ? static_cast<int>(x.size()) / D : 0; }
  double* row(int i) { return x.data() + static_cast<size_t>(i) * D; }
  const double* row(int i) const { return x.data() + static_cast<size_t>(i) * D; }
  int best() const {
    int b = 0;
    for (int i = 1; i < size(); ++i)
      if (f[i].fitness < f[b].fitness) b = i;
    return b;
  }
  // Indices sorted by fitness (ties by index: deterministic).
  std::vector<int> ranking() const {
    std::vector<int> idx(size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return f[a].fitness < f[b].fitness; });
    return idx;
  }
};

// Initial population size: the solver's rule `rule_np`, or the warm start's when designs seed it.
inline int initialPopulationSize(int rule_np, const OptimizerSettings& s) {
  return !s.initial_designs.empty() && s.warm_population > 0 ? s.warm_population : rule_np;
}

// Uniform random population, individual i from its own stream (seed, 0, i), the first ones replaced by the
// warm-start designs (OptimizerSettings::initial_designs); evaluated and recorded.
inline void initPopulation(const Problem& p, int NP, const OptimizerSettings& s, ParallelEvaluator& ev,
                           RunTracker& tr, Population* pop) {
  pop->D = p.dimension();
  pop->x.assign(static_cast<size_t>(NP) * pop->D, 0.0);
  const auto& lo = p.lowerBounds();
  const auto& hi = p.upperBounds();
  for (int i = 0; i < NP; ++i) {
    Rng rng(s.seed, 0, static_cast<uint64_t>(i));
    for (int j = 0; j < pop->D; ++j) pop->row(i)[j] = rng.uniform(lo[j], hi[j]);
  }
  // Warm start: the designs themselves, then the rest of the seeded part scattered around them in turn
  // (uniform within +-r of each bound range, r log-uniform in the spread range: near and far at once): a
  // neighbouring task's optimum is rarely feasible for this one, its neighbourhood often is.
  std::vector<const std::vector<double>*> designs;
  for (const auto& d : s.initial_designs)
    if (d.size() == static_cast<size_t>(pop->D)) designs.push_back(&d);
  const int seeded = designs.empty() ? 0
                                     : std::clamp(static_cast<int>(std::lround(s.warm_seeded_fraction * NP)),
                                                  std::min<int>(NP, static_cast<int>(designs.size())), NP);
  for (int i = 0; i < seeded; ++i) {
    const std::vector<double>& d = *designs[i % designs.size()];
    const bool exact = i < static_cast<int>(designs.size());
    Rng rng(s.seed, 1, static_cast<uint64_t>(i));
    const double radius =
        exact ? 0.0 : s.warm_spread_min * std::pow(s.warm_spread_max / s.warm_spread_min, rng.uniform());
    for (int j = 0; j < pop->D; ++j) {
      const double spread = radius * (hi[j] - lo[j]);
      pop->row(i)[j] = std::clamp(d[j] + rng.uniform(-spread, spread), lo[j], hi[j]);
    }
  }
  const int n = static_cast<int>(std::min<long>(NP, std::max<long>(tr.remaining(), 1)));
  ev.evaluate(pop->x, n, &pop->f);
  tr.record(pop->x, pop->f, n);
  pop->x.resize(static_cast<size_t>(n) * pop->D);
  pop->f.resize(n);
}

// Distinct random indices in [0, n) avoiding `avoid` (up to 3 values, -1 = none).
inline int pickIndex(Rng& rng, int n, int a = -1, int b = -1, int c = -1, int d = -1, int e = -1) {
  for (int guard = 0; guard < 1000; ++guard) {
    const int r = rng.index(n);
    if (r != a && r != b && r != c && r != d && r != e) return r;
  }
  return rng.index(n);
}

// A mutant coordinate outside the bounds goes half way from the parent to the bound (SHADE's rule).
inline double repair(double v, double parent, double lo, double hi) {
  if (v < lo) return 0.5 * (lo + parent);
  if (v > hi) return 0.5 * (hi + parent);
  return v;
}

}  // namespace jump::planner
