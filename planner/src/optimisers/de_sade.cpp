// SaDE (Qin, Huang, Suganthan 2009, paper ref. 20): four strategies whose selection probabilities follow
// their success rates over a learning period LP; F ~ N(0.5, 0.3) per individual; CR ~ N(CRm_k, 0.1) with
// CRm_k the median of strategy k's successful CRs over the learning period.
#include <cmath>
#include <deque>

#include "optimisers/de_common.h"
#include "optimisers/de_optimizers.h"

namespace jump::planner {
namespace {

constexpr int kStrategies = 4;  // rand/1/bin, rand-to-best/2/bin, rand/2/bin, current-to-rand/1
constexpr int kLearningPeriod = 50;

double median(std::vector<double> v) {
  if (v.empty()) return 0.5;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One generation's outcome per strategy: successes, failures, the successful CRs.
struct GenStats {
  std::array<int, kStrategies> ns{}, nf{};
  std::array<std::vector<double>, kStrategies> cr_ok;
};

// The strategies' probabilities and CR medians, learnt from the last kLearningPeriod generations.
struct SadeMemory {
  std::array<double, kStrategies> prob{}, crm{};
  std::deque<GenStats> generations;
};

class Sade : public Optimizer {
 public:
  explicit Sade(DeParameters prm) : prm_(prm) {}
  std::string name() const override { return "sade"; }
  OptimizerResult minimize(const Problem& p, const OptimizerSettings& s) override {
    const int NP =
        initialPopulationSize(prm_.population > 0 ? prm_.population : std::max(50, 5 * p.dimension()), s);
    RunTracker tr(p, s);
    ParallelEvaluator ev(p, s.threads);
    Population pop;
    initPopulation(p, NP, s, ev, tr, &pop);
    std::vector<double> trials(pop.x.size());
    std::vector<Evaluation> te;
    SadeMemory mem;
    mem.prob.fill(1.0 / kStrategies);
    mem.crm.fill(0.5);
    std::vector<int> strat;
    std::vector<double> crs;
    for (uint64_t g = 1; !tr.shouldStop(); ++g) {
      const int n = pop.size();
      const int best = pop.best();
      strat.assign(n, 0);
      crs.assign(n, 0.0);
      for (int i = 0; i < n; ++i) {
        Rng rng(s.seed, g, static_cast<uint64_t>(i));
        makeTrial(p, pop, i, best, mem, rng, trials.data() + static_cast<size_t>(i) * pop.D, &strat[i], &crs[i]);
      }
      const int m = static_cast<int>(std::min<long>(n, tr.remaining()));
      ev.evaluate(trials, m, &te);
      tr.record(trials, te, m);
      mem.generations.push_back(select(trials, te, m, strat, crs, &pop));
      if (static_cast<int>(mem.generations.size()) > kLearningPeriod) mem.generations.pop_front();
      if (g > static_cast<uint64_t>(kLearningPeriod)) learn(&mem);
      tr.generationDone();
    }
    return tr.finish();
  }

 private:
  // Trial u of individual i: a strategy by roulette over the probabilities, F ~ N(0.5, 0.3), CR ~ N(CRm, 0.1).
  static void makeTrial(const Problem& p, const Population& pop, int i, int best, const SadeMemory& mem, Rng& rng,
                        double* u, int* strategy, double* cr) {
    const int D = pop.D, n = pop.size();
    const auto& lo = p.lowerBounds();
    const auto& hi = p.upperBounds();
    double r = rng.uniform(), acc = 0;
    int k = kStrategies - 1;
    for (int q = 0; q < kStrategies; ++q) {
      acc += mem.prob[q];
      if (r < acc) {
        k = q;
        break;
      }
    }
    *strategy = k;
    const double F = std::min(2.0, std::max(0.05, rng.normal(0.5, 0.3)));
    double CR = rng.normal(mem.crm[k], 0.1);
    for (int t = 0; t < 100 && (CR < 0.0 || CR > 1.0); ++t) CR = rng.normal(mem.crm[k], 0.1);
    CR = std::min(1.0, std::max(0.0, CR));
    *cr = CR;
    const int r1 = pickIndex(rng, n, i), r2 = pickIndex(rng, n, i, r1), r3 = pickIndex(rng, n, i, r1, r2);
    const int r4 = pickIndex(rng, n, i, r1, r2, r3), r5 = pickIndex(rng, n, i, r1, r2, r3, r4);
    const double K = rng.uniform();
    const int jr = rng.index(D);
    const double* xi = pop.row(i);
    for (int j = 0; j < D; ++j) {
      double v;
      const double* X1 = pop.row(r1);
      const double* X2 = pop.row(r2);
      const double* X3 = pop.row(r3);
      const double* X4 = pop.row(r4);
      const double* X5 = pop.row(r5);
      const double* XB = pop.row(best);
      switch (k) {
        case 0: v = X1[j] + F * (X2[j] - X3[j]); break;
        case 1: v = xi[j] + F * (XB[j] - xi[j]) + F * (X1[j] - X2[j]) + F * (X3[j] - X4[j]); break;
        case 2: v = X1[j] + F * (X2[j] - X3[j]) + F * (X4[j] - X5[j]); break;
        default: v = xi[j] + K * (X1[j] - xi[j]) + F * (X2[j] - X3[j]); break;
      }
      const bool take = k == 3 || j == jr || rng.uniform() < CR;  // current-to-rand has no crossover
      u[j] = take ? repair(v, xi[j], lo[j], hi[j]) : xi[j];
    }
  }

  // Greedy selection of the first m trials; counts each strategy's successes and failures.
  static GenStats select(const std::vector<double>& trials, const std::vector<Evaluation>& te, int m,
                         const std::vector<int>& strat, const std::vector<double>& crs, Population* pop) {
    const int D = pop->D;
    GenStats st;
    for (int i = 0; i < m; ++i) {
      if (te[i].fitness <= pop->f[i].fitness) {
        if (te[i].fitness < pop->f[i].fitness) {
          ++st.ns[strat[i]];
          st.cr_ok[strat[i]].push_back(crs[i]);
        }
        std::copy(trials.begin() + static_cast<long>(i) * D, trials.begin() + static_cast<long>(i + 1) * D,
                  pop->row(i));
        pop->f[i] = te[i];
      } else {
        ++st.nf[strat[i]];
      }
    }
    return st;
  }

  // Strategy probabilities and CR medians from the last LP generations.
  static void learn(SadeMemory* mem) {
    std::array<double, kStrategies> S{};
    double sum = 0;
    for (int q = 0; q < kStrategies; ++q) {
      double ns = 0, nf = 0;
      std::vector<double> ok;
      for (const auto& gs : mem->generations) {
        ns += gs.ns[q];
        nf += gs.nf[q];
        ok.insert(ok.end(), gs.cr_ok[q].begin(), gs.cr_ok[q].end());
      }
      S[q] = (ns + nf > 0 ? ns / (ns + nf) : 0.0) + 0.01;
      sum += S[q];
      if (!ok.empty()) mem->crm[q] = median(ok);
    }
    for (int q = 0; q < kStrategies; ++q) mem->prob[q] = S[q] / sum;
  }

  DeParameters prm_;
};

}  // namespace

std::unique_ptr<Optimizer> makeSade(const DeParameters& p) { return std::make_unique<Sade>(p); }

}  // namespace jump::planner
