// makeOptimizer: the hand-written DE variants by name, anything else from the NLopt adapters.
#include <stdexcept>

#include "optimisers/de_optimizers.h"
#include "jump_planner/nlopt_optimizer.h"
#include "jump_planner/optimizer.h"

namespace jump::planner {

std::vector<std::string> optimizerNames() {
  std::vector<std::string> names = {"de", "sade", "lshade", "jso"};
  for (const auto& n : nloptOptimizerNames()) names.push_back(n);
  return names;
}

std::unique_ptr<Optimizer> makeOptimizer(const std::string& name) {
  const DeParameters defaults;
  if (name == "de") return makeClassicDe(defaults);
  if (name == "sade") return makeSade(defaults);
  if (name == "lshade") return makeLshade(defaults);
  if (name == "jso") return makeJso(defaults);
  if (auto o = makeNloptOptimizer(name)) return o;
  std::string known;
  for (const auto& n : optimizerNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown solver '" + name + "' (known: " + known + ")");
}

}  // namespace jump::planner
