// Micro-benchmarks of the neighbour search: cost per sphere of a list build
// for radius ratios 1, 3 and 10 at the same solid fraction, to show that
// polydispersity does not blow up the cost (size-class grids, smaller sphere
// owns the pair).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "demfem/core/neighbour_list.hpp"
#include "demfem/core/spatial_sort.hpp"

namespace {

using namespace demfem;

// Random spheres with radii log-uniform in [r0, ratio r0], placed without
// regard to overlap at a nominal solid fraction of 0.3 in a periodic box.
Particles random_spheres(size_t n, double ratio, Domain& domain) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r0 = 1.0;
  Particles p;
  double volume = 0.0;
  std::vector<double> radii(n);
  for (double& r : radii) {
    r = r0 * std::exp(u(rng) * std::log(ratio));
    volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  const double side = std::cbrt(volume / 0.3);
  domain.bounded = true;
  domain.lo = {0, 0, 0};
  domain.hi = {side, side, side};
  domain.periodic = {true, true, true};
  for (size_t i = 0; i < n; ++i)
    p.add(static_cast<int64_t>(i + 1), 0, radii[i], 1.0, 0.0, {u(rng) * side, u(rng) * side, u(rng) * side});
  return p;
}

void BM_NeighbourBuild(benchmark::State& state) {
  const double ratio = static_cast<double>(state.range(0));
  Domain domain;
  Particles p = random_spheres(100000, ratio, domain);
  NeighbourList nl;
  nl.skin = 0.2;
  // sorted by cell, as a Simulation keeps them
  double r_min = p.radius[0];
  for (double r : p.radius) r_min = std::min(r_min, r);
  p.permute(spatial_sort_order(p, domain, 2.0 * r_min + nl.skin));
  for (auto _ : state) {
    nl.build(p, domain, {});
    benchmark::DoNotOptimize(nl.partner.data());
  }
  state.counters["pairs_per_sphere"] = static_cast<double>(nl.pairs()) / static_cast<double>(p.size());
  state.counters["ns_per_sphere"] =
      benchmark::Counter(static_cast<double>(p.size()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NeighbourBuild)->Arg(1)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace
