// L-SHADE (Tanabe, Fukunaga 2014) and jSO (Brest, Maucec, Boskovic 2017): success-history memories of F
// and CR, current-to-pbest/1 with an archive, linear population size reduction.
// With a priority (lexicographic) fitness a success's raw improvement spans tens of orders of magnitude,
// so the memory weights use the log-ratio of parent and trial fitness instead (docs/planner.md, "Solvers").
#include <cmath>

#include "optimisers/de_common.h"
#include "optimisers/de_optimizers.h"

namespace jump::planner {
namespace {

struct ShadeVariant {
  const char* name;
  bool jso;
};

double improvementWeight(double parent, double trial) {
  const double a = std::max(parent, 1e-300), b = std::max(trial, 1e-300);
  return std::max(1e-12, std::log(a) - std::log(b));
}

// One run's adaptive state: the success-history memories, the archive, the generation's trials and their
// parameters.
struct ShadeRun {
  int D = 0, H = 0;
  bool jso = false;
  double arc_rate = 0;
  std::vector<double> MF, MCR;
  int mem_k = 0;
  std::vector<double> archive;  // rows of D
  std::vector<double> trials;
  std::vector<Evaluation> te;
  std::vector<double> Fi, CRi;
  // The generation's successes: F, CR and improvement weight of each.
  std::vector<double> SF, SCR, W;
};

class Shade : public Optimizer {
 public:
  Shade(DeParameters prm, ShadeVariant v) : prm_(prm), v_(v) {}
  std::string name() const override { return v_.name; }

  OptimizerResult minimize(const Problem& p, const OptimizerSettings& s) override {
    const int D = p.dimension();
    const bool jso = v_.jso;
    const int NP0 = initialPopulationSize(prm_.population > 0 ? prm_.population
                                          : jso ? static_cast<int>(std::round(25.0 * std::log(D) * std::sqrt(D)))
                                                : 18 * D,
                                          s);
    const int NPmin = 4;
    const double max_nfe = static_cast<double>(s.max_evaluations);

    RunTracker tr(p, s);
    ParallelEvaluator ev(p, s.threads);
    Population pop;
    initPopulation(p, NP0, s, ev, tr, &pop);
    ShadeRun run;
    run.D = D;
    run.jso = jso;
    run.H = jso ? 5 : 6;
    run.arc_rate = jso ? 1.0 : 2.6;
    run.MF.assign(run.H, jso ? 0.3 : 0.5);
    run.MCR.assign(run.H, jso ? 0.8 : 0.5);
    if (jso) run.MF[run.H - 1] = run.MCR[run.H - 1] = 0.9;

    for (uint64_t g = 1; !tr.shouldStop(); ++g) {
      const double nfe = static_cast<double>(tr.evaluations());
      const double prog = std::min(1.0, nfe / max_nfe);
      makeTrials(p, s.seed, g, prog, pop, &run);
      const int m = static_cast<int>(std::min<long>(pop.size(), tr.remaining()));
      ev.evaluate(run.trials, m, &run.te);
      tr.record(run.trials, run.te, m);
      select(s.seed, g, m, &pop, &run);
      updateMemory(&run);
      // Linear population size reduction: drop the worst.
      const long nfe_now = tr.evaluations();
      const int target = std::max(
          NPmin, static_cast<int>(std::round(NP0 + (NPmin - NP0) * std::min(1.0, nfe_now / max_nfe))));
      if (target < pop.size()) reduce(target, &pop, &run);
      tr.generationDone();
    }
    return tr.finish();
  }

 private:
  // current-to-pbest/1/bin trials with F and CR drawn from the memories, individual i from its own stream.
  static void makeTrials(const Problem& p, uint64_t seed, uint64_t g, double prog, const Population& pop,
                         ShadeRun* run) {
    const int D = run->D, H = run->H, n = pop.size();
    const bool jso = run->jso;
    const auto& lo = p.lowerBounds();
    const auto& hi = p.upperBounds();
    const double pbest_rate = jso ? 0.25 - 0.125 * prog : 0.11;
    const int pcount = std::max(2, static_cast<int>(std::round(pbest_rate * n)));
    const std::vector<int> rank = pop.ranking();
    const int na = static_cast<int>(run->archive.size()) / D;
    run->trials.assign(static_cast<size_t>(n) * D, 0.0);
    run->Fi.assign(n, 0.5);
    run->CRi.assign(n, 0.5);
    for (int i = 0; i < n; ++i) {
      Rng rng(seed, g, static_cast<uint64_t>(i));
      const int r = rng.index(H);
      double CR = run->MCR[r] < 0 ? 0.0 : std::min(1.0, std::max(0.0, rng.normal(run->MCR[r], 0.1)));
      double F = 0;
      for (int t = 0; t < 100 && F <= 0.0; ++t) F = rng.cauchy(run->MF[r], 0.1);
      F = std::min(1.0, std::max(1e-3, F));
      if (jso) {
        if (prog < 0.25) CR = std::max(CR, 0.7);
        else if (prog < 0.5) CR = std::max(CR, 0.6);
        if (prog < 0.6 && F > 0.7) F = 0.7;
      }
      run->Fi[i] = F;
      run->CRi[i] = CR;
      const double Fw = !jso ? F : prog < 0.2 ? 0.7 * F : prog < 0.4 ? 0.8 * F : 1.2 * F;
      const int pb = rank[rng.index(pcount)];
      const int r1 = pickIndex(rng, n, i);
      // r2 from population U archive, distinct from i and r1.
      int r2 = -1;
      for (int t = 0; t < 1000; ++t) {
        const int c = rng.index(n + na);
        if (c != i && c != r1) {
          r2 = c;
          break;
        }
      }
      if (r2 < 0) r2 = pickIndex(rng, n, i);
      const double* X2 = r2 < n ? pop.row(r2) : run->archive.data() + static_cast<size_t>(r2 - n) * D;
      const double* xi = pop.row(i);
      const double* XP = pop.row(pb);
      const double* X1 = pop.row(r1);
      const int jr = rng.index(D);
      double* u = run->trials.data() + static_cast<size_t>(i) * D;
      for (int j = 0; j < D; ++j) {
        if (j == jr || rng.uniform() < CR) {
          const double v = xi[j] + Fw * (XP[j] - xi[j]) + F * (X1[j] - X2[j]);
          u[j] = repair(v, xi[j], lo[j], hi[j]);
        } else {
          u[j] = xi[j];
        }
      }
    }
  }

  // Selection of the first m trials, the replaced parents into the archive, the successes' parameters.
  static void select(uint64_t seed, uint64_t g, int m, Population* pop, ShadeRun* run) {
    const int D = run->D;
    run->SF.clear();
    run->SCR.clear();
    run->W.clear();
    Rng arc_rng(seed, g, 0xA5C11Eull);
    const int arc_max = std::max(0, static_cast<int>(std::round(run->arc_rate * pop->size())));
    std::vector<double>& archive = run->archive;
    for (int i = 0; i < m; ++i) {
      const Evaluation& trial = run->te[i];
      if (!(trial.fitness <= pop->f[i].fitness)) continue;  // a NaN on either side keeps the parent
      if (trial.fitness < pop->f[i].fitness) {
        run->SF.push_back(run->Fi[i]);
        run->SCR.push_back(run->CRi[i]);
        run->W.push_back(improvementWeight(pop->f[i].fitness, trial.fitness));
        // Parent into the archive (random replacement when full).
        if (arc_max > 0) {
          if (static_cast<int>(archive.size()) / D < arc_max) {
            archive.insert(archive.end(), pop->row(i), pop->row(i) + D);
          } else {
            const int k = arc_rng.index(arc_max);
            std::copy(pop->row(i), pop->row(i) + D, archive.begin() + static_cast<long>(k) * D);
          }
        }
      }
      std::copy(run->trials.begin() + static_cast<long>(i) * D, run->trials.begin() + static_cast<long>(i + 1) * D,
                pop->row(i));
      pop->f[i] = trial;
    }
  }

  // Memory update: weighted Lehmer mean of F (and of CR for jSO), weighted mean of CR (L-SHADE).
  static void updateMemory(ShadeRun* run) {
    const int H = run->H;
    const bool jso = run->jso;
    int& mem_k = run->mem_k;
    const std::vector<double>& SF = run->SF;
    const std::vector<double>& SCR = run->SCR;
    if (SF.empty() || (jso && mem_k == H - 1)) return;
    double wsum = 0, f2 = 0, f1 = 0, c2 = 0, c1 = 0, cm = 0, crmax = 0;
    for (double w : run->W) wsum += w;
    for (size_t k = 0; k < SF.size(); ++k) {
      const double w = run->W[k] / wsum;
      f2 += w * SF[k] * SF[k];
      f1 += w * SF[k];
      c2 += w * SCR[k] * SCR[k];
      c1 += w * SCR[k];
      cm += w * SCR[k];
      crmax = std::max(crmax, SCR[k]);
    }
    std::vector<double>& MF = run->MF;
    std::vector<double>& MCR = run->MCR;
    const double newF = f1 > 0 ? f2 / f1 : MF[mem_k];
    double newCR = jso ? (c1 > 0 ? c2 / c1 : 0.0) : cm;
    if (crmax == 0.0 || MCR[mem_k] < 0) newCR = -1.0;  // terminal value: CR = 0 from now on
    if (jso) {
      MF[mem_k] = 0.5 * (MF[mem_k] + newF);
      MCR[mem_k] = newCR < 0 ? newCR : 0.5 * (MCR[mem_k] + newCR);
    } else {
      MF[mem_k] = newF;
      MCR[mem_k] = newCR;
    }
    mem_k = (mem_k + 1) % (jso ? H - 1 : H);
  }

  // Keeps the best `target` individuals and shrinks the archive with the population.
  static void reduce(int target, Population* pop, ShadeRun* run) {
    const int D = run->D;
    const std::vector<int> order = pop->ranking();
    Population next;
    next.D = D;
    for (int k = 0; k < target; ++k) {
      next.x.insert(next.x.end(), pop->row(order[k]), pop->row(order[k]) + D);
      next.f.push_back(pop->f[order[k]]);
    }
    *pop = std::move(next);
    const int amax = static_cast<int>(std::round(run->arc_rate * target));
    if (static_cast<int>(run->archive.size()) / D > amax) run->archive.resize(static_cast<size_t>(amax) * D);
  }

  DeParameters prm_;
  ShadeVariant v_;
};

}  // namespace

std::unique_ptr<Optimizer> makeLshade(const DeParameters& p) {
  return std::make_unique<Shade>(p, ShadeVariant{"lshade", false});
}
std::unique_ptr<Optimizer> makeJso(const DeParameters& p) { return std::make_unique<Shade>(p, ShadeVariant{"jso", true}); }

}  // namespace jump::planner
