// Paper Algorithm 1: DE/rand/1/bin with greedy one-to-one selection and a best-so-far D_opt.
#include "optimisers/de_common.h"
#include "optimisers/de_optimizers.h"

namespace jump::planner {
namespace {

class ClassicDe : public Optimizer {
 public:
  explicit ClassicDe(DeParameters prm) : prm_(prm) {}
  std::string name() const override { return "de"; }
  OptimizerResult minimize(const Problem& p, const OptimizerSettings& s) override {
    const int D = p.dimension();
    const int NP = initialPopulationSize(prm_.population > 0 ? prm_.population : 10 * D, s);
    const auto& lo = p.lowerBounds();
    const auto& hi = p.upperBounds();
    RunTracker tr(p, s);
    ParallelEvaluator ev(p, s.threads);
    Population pop;
    initPopulation(p, NP, s, ev, tr, &pop);
    std::vector<double> trials(pop.x.size());
    std::vector<Evaluation> te;
    for (uint64_t g = 1; !tr.shouldStop(); ++g) {
      const int n = pop.size();
      for (int i = 0; i < n; ++i) {
        Rng rng(s.seed, g, static_cast<uint64_t>(i));  // one stream per individual per generation
        const int r1 = pickIndex(rng, n, i), r2 = pickIndex(rng, n, i, r1), r3 = pickIndex(rng, n, i, r1, r2);
        const int jr = rng.index(D);
        double* u = trials.data() + static_cast<size_t>(i) * D;
        for (int j = 0; j < D; ++j) {
          const double xi = pop.row(i)[j];
          if (j == jr || rng.uniform() < prm_.CR) {
            const double v = pop.row(r1)[j] + prm_.F * (pop.row(r2)[j] - pop.row(r3)[j]);
            u[j] = repair(v, xi, lo[j], hi[j]);
          } else {
            u[j] = xi;
          }
        }
      }
      const int m = static_cast<int>(std::min<long>(n, tr.remaining()));
      ev.evaluate(trials, m, &te);
      tr.record(trials, te, m);
      for (int i = 0; i < m; ++i)
        if (te[i].fitness <= pop.f[i].fitness) {  // greedy selection
          std::copy(trials.begin() + static_cast<long>(i) * D, trials.begin() + static_cast<long>(i + 1) * D, pop.row(i));
          pop.f[i] = te[i];
        }
      tr.generationDone();
    }
    return tr.finish();
  }

 private:
  DeParameters prm_;
};

}  // namespace

std::unique_ptr<Optimizer> makeClassicDe(const DeParameters& p) { return std::make_unique<ClassicDe>(p); }

}  // namespace jump::planner
