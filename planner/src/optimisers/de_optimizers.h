#pragma once
// The hand-written DE variants behind makeOptimizer ("de", "sade", "lshade", "jso").
#include <memory>

#include "jump_planner/optimizer.h"

namespace jump::planner {

struct DeParameters {
  int population = 0;  // 0 = the variant's own rule
  double F = 0.5, CR = 0.9;  // classic DE
};

std::unique_ptr<Optimizer> makeClassicDe(const DeParameters& p);  // paper Algorithm 1, DE/rand/1/bin
std::unique_ptr<Optimizer> makeSade(const DeParameters& p);       // Qin, Huang, Suganthan 2009
std::unique_ptr<Optimizer> makeLshade(const DeParameters& p);     // Tanabe, Fukunaga 2014
std::unique_ptr<Optimizer> makeJso(const DeParameters& p);        // Brest, Maucec, Boskovic 2017

}  // namespace jump::planner
