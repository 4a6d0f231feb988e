// Coefficients per pair of parts (*DEMFEM_DE_PAIR), in one deck of five
// isolated pairs of identical spheres (r = 1 mm, E = 1e9 Pa, nu = 0.3,
// rho = 2500 kg/m^3, Hertz-Mindlin; the global FRIC 0.1 and COR 1):
//   A  part 1 on part 1, oblique:  the global FRIC 0.1
//   B  part 1 on part 2, oblique:  FRIC 0.4 (*DEMFEM_DE_PAIR 1, 2)
//   C  part 3 on part 3, head-on:  COR 0.5  (*DEMFEM_DE_PAIR 3, 3)
//   D  part 3 on part 4, head-on:  COR 0.8  (*DEMFEM_DE_PAIR 3, 4)
//   E  part 4 on part 4, head-on:  the global COR 1
// Sliding throughout the contact (the slip 0.45 m/s against 0.1 m/s of
// approach, more than 7/2 FRIC (1 + e) times it, so it never sticks), the
// tangential impulse is FRIC times the normal one: the ratio of the moving
// sphere's tangential to normal velocity change is the pair's FRIC. A
// head-on Hertz impact rebounds at the pair's COR (the damping of
// LIGGGHTS's `model hertz` from beta(COR)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "demfem/core/simulation.hpp"
#include "demfem/io/deck.hpp"
#include "validation/validation_support.hpp"

namespace demfem {
namespace {

constexpr double kR = 1e-3, kVn = 0.1, kVt = 0.45;
constexpr double kGap = 1e-6;    // between the spheres at the start
constexpr double kApart = 0.05;  // between the pairs, along z

struct Pair {
  int64_t target, mover;  // node ids; the target rests at the origin of the pair
  int pid_target, pid_mover;
  bool oblique;
};
const Pair kPairs[] = {
    {1, 2, 1, 1, true}, {3, 4, 1, 2, true}, {5, 6, 3, 3, false}, {7, 8, 3, 4, false}, {9, 10, 4, 4, false}};

std::string deck() {
  std::string d =
      "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-3\n*CONTROL_TIMESTEP\n2.5e-7\n"
      "*CONTROL_DISCRETE_ELEMENT\n$ NDAMP,TDAMP,FRIC,FRICR,NORMK,SHEARK\n0.0,0.0,0.1,0.0,0.01,0.2857\n"
      "*DEMFEM_DE_MODEL\n$ MODEL,COR\n1,1.0\n"
      "*DEMFEM_DE_PAIR\n$     PIDI      PIDJ      FRIC     FRICR     FRICT       COR     NDAMP     TDAMP\n"
      "         1         2       0.4\n"
      "3,3,,,,0.5\n"
      "4,3,,,,0.8\n"
      "*MAT_ELASTIC\n1,2500.0,1.0e9,0.3\n";
  for (int pid = 1; pid <= 4; ++pid)
    d += "*PART\npart " + std::to_string(pid) + "\n" + std::to_string(pid) + ",0,1\n";
  d += "*NODE\n";
  char line[160];
  for (size_t k = 0; k < std::size(kPairs); ++k) {
    const Pair& p = kPairs[k];
    const double z = kApart * static_cast<double>(k);
    std::snprintf(line, sizeof line, "%lld,0.0,0.0,%.17g\n%lld,%.17g,0.0,%.17g\n",
                  static_cast<long long>(p.target), z, static_cast<long long>(p.mover), 2.0 * kR + kGap, z);
    d += line;
  }
  d += "*ELEMENT_DISCRETE_SPHERE\n";
  for (const Pair& p : kPairs) {
    std::snprintf(line, sizeof line, "%lld,%d,0,0,%.17g\n%lld,%d,0,0,%.17g\n",
                  static_cast<long long>(p.target), p.pid_target, kR, static_cast<long long>(p.mover),
                  p.pid_mover, kR);
    d += line;
  }
  d += "*INITIAL_VELOCITY_NODE\n";
  for (const Pair& p : kPairs) {
    std::snprintf(line, sizeof line, "%lld,%.17g,%.17g,0.0\n", static_cast<long long>(p.mover), -kVn,
                  p.oblique ? kVt : 0.0);
    d += line;
  }
  return d + "*END\n";
}

struct Impact {
  Vec3 v0, v1;         // the mover's velocity before and after
  Vec3 normal;         // target to mover at the deepest overlap
  double deepest = 0;  // overlap
  bool slid = true;    // |Ft| = FRIC |Fn| on every contact step
  int contact_steps = 0;
};

// Runs the deck and follows each pair's mover.
std::vector<Impact> run(const double* fric) {
  const world::WorldModel d = io::parse_deck(deck(), "pairs.k");
  EXPECT_EQ(d.dem.pairs.size(), 3u);
  Simulation sim(d.dem, d.spheres, d.loading, d.time);
  const size_t n = std::size(kPairs);
  std::vector<Impact> out(n);
  auto row = [&](int64_t id) {
    const Particles& q = sim.particles();
    for (size_t i = 0; i < q.size(); ++i)
      if (q.id[i] == id) return i;
    ADD_FAILURE() << "no sphere " << id;
    return size_t{0};
  };
  for (size_t k = 0; k < n; ++k) out[k].v0 = sim.particles().v[row(kPairs[k].mover)];
  std::vector<Vec3> v, w;
  while (sim.time() < d.time.end_time) {
    if (sim.step() != Status::Ok) {
      ADD_FAILURE() << sim.last_error();
      break;
    }
    const Particles& q = sim.particles();
    for (size_t k = 0; k < n; ++k) {
      const size_t a = row(kPairs[k].target), b = row(kPairs[k].mover);
      const Vec3 ab = q.x[b] - q.x[a];
      const double overlap = 2.0 * kR - norm(ab);
      if (overlap <= 0.0) continue;
      Impact& im = out[k];
      ++im.contact_steps;
      const Vec3 nrm = validation::unit(ab);
      if (overlap > im.deepest) {
        im.deepest = overlap;
        im.normal = nrm;
      }
      // The mover's contact force of this step: only its pair touches it.
      const Vec3 f = q.f[b];
      const double fn = dot(f, nrm);
      const double ft = norm(f - fn * nrm);
      if (fric[k] > 0.0) im.slid = im.slid && std::fabs(ft - fric[k] * std::fabs(fn)) <= 1e-9 * std::fabs(fn);
    }
  }
  sim.synchronous_velocities(v, w);
  for (size_t k = 0; k < n; ++k) out[k].v1 = v[row(kPairs[k].mover)];
  return out;
}

TEST(ContactPair, SlidingImpactsChangeVelocityInTheRatioOfEachPairsFric) {
  const double fric[] = {0.1, 0.4, 0.0, 0.0, 0.0};
  const std::vector<Impact> got = run(fric);
  for (size_t k : {size_t{0}, size_t{1}}) {
    const Impact& im = got[k];
    ASSERT_GT(im.contact_steps, 100) << "pair " << k;
    const Vec3 dv = im.v1 - im.v0;
    const double dvn = dot(dv, im.normal);
    const double dvt = norm(dv - dvn * im.normal);
    const double ratio = dvt / dvn;
    std::printf("pair %c: FRIC %.2f, |dv_t| / dv_n = %.6f (error %.3f %%), %d contact steps\n", 'A' + int(k),
                fric[k], ratio, 100.0 * validation::relative_error(ratio, fric[k]), im.contact_steps);
    EXPECT_TRUE(im.slid) << "pair " << k << " stuck for a step";
    EXPECT_LT(validation::relative_error(ratio, fric[k]), 0.01) << "pair " << k;
  }
}

TEST(ContactPair, HeadOnHertzImpactsReboundAtEachPairsCor) {
  const double fric[] = {0.1, 0.4, 0.0, 0.0, 0.0};
  const std::vector<Impact> got = run(fric);
  const double cor[] = {0.0, 0.0, 0.5, 0.8, 1.0};
  for (size_t k : {size_t{2}, size_t{3}, size_t{4}}) {
    const Impact& im = got[k];
    ASSERT_GT(im.contact_steps, 100) << "pair " << k;
    // Momentum is shared equally: the relative rebound is that of the mover
    // measured in the pair's centre of mass frame, e = -(v1 - vc) / (v0 - vc).
    const double vc = 0.5 * im.v0.x;
    const double e = -(im.v1.x - vc) / (im.v0.x - vc);
    std::printf("pair %c: COR %.2f, rebound e = %.6f (error %.3f %%)\n", 'A' + int(k), cor[k], e,
                100.0 * validation::relative_error(e, cor[k]));
    EXPECT_LT(validation::relative_error(e, cor[k]), 0.01) << "pair " << k;
  }
}

}  // namespace
}  // namespace demfem
