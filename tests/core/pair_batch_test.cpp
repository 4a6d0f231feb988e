// Checks core/src/pair_batch.cpp: the batched kernel gives what the general
// kernel of forces.cpp gives (forces, torques, springs, the linear dashpot's
// history, contact flags, recorded pair forces, counts, elastic energy, the
// deep-overlap guard) on random polydisperse packings of one and of two
// parts, for both normal laws, with and without friction and rolling,
// through steps that open and close contacts (so springs are created,
// carried and forgotten, and linear contacts get their exit impulses), over
// batches of every fill. The general kernel has its own tests against the
// laws' reference values (law_*_test.cpp, simulation_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../../core/src/pair_kernels.hpp"
#include "demfem/core/forces.hpp"
#include "support/builders.hpp"

namespace demfem {
namespace {

struct Case {
  int parts;
  double fric;
  int spheres;
  bool periodic = false;  // along x and y (pairs across the sides)
  NormalLaw law = NormalLaw::Hertz;
  double fricr = 0.0;  // rolling
};

// Spheres of radius 1 mm +- 30 % scattered in a cube so that many overlap
// by up to a few per cent, moving and spinning at random.
Particles random_packing(const Model& m, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  const double side = 1e-3 * 1.6 * std::cbrt(static_cast<double>(count));
  for (int s = 0; s < count; ++s) {
    const double r = 1e-3 * (0.7 + 0.6 * u(rng));
    const int32_t part = static_cast<int32_t>(s % m.parts.size());
    const double rho = m.materials[static_cast<size_t>(m.parts[static_cast<size_t>(part)].material)].density;
    const double mass = test::sphere_mass(r, rho);
    p.add(s + 1, part, r, mass, 0.4 * mass * r * r, {side * u(rng), side * u(rng), side * u(rng)},
          {0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5)},
          {50.0 * (u(rng) - 0.5), 50.0 * (u(rng) - 0.5), 50.0 * (u(rng) - 0.5)});
  }
  return p;
}

Model batch_model(const Case& c) {
  Model m = test::one_material(2500.0, 1e7, 0.3);
  m.de.law = c.law;
  m.de.cor = 0.5;
  m.de.ndamp = 0.4;  // the linear law's
  m.de.tdamp = 0.3;
  m.de.normk = 0.05;
  m.de.fric = c.fric;
  m.de.fricr = c.fricr;
  if (c.parts == 2) {
    m.materials.push_back({2, 7800.0, 2e8, 0.25});
    Part q;
    q.id = 2;
    q.material = 1;
    m.parts.push_back(q);
    DePair pair;
    pair.part_i = 0;
    pair.part_j = 1;
    pair.cor = 0.3;
    pair.ndamp = 0.2;
    if (c.fric > 0.0) pair.fric = 0.8;
    if (c.fricr > 0.0) pair.fricr = 0.3;
    m.pairs.push_back(pair);
  }
  return m;
}

// The same operations in the same order; the compiler may fuse a
// multiply-add in one kernel and not in the other, so the two agree to
// rounding: within 1e-12 of the largest such value in the packing (a sum
// that cancels to nearly nothing keeps the absolute error of its terms).
void expect_same(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what, int step) {
  ASSERT_EQ(a.size(), b.size());
  double scale = 0.0;
  for (const Vec3& x : a) scale = std::max(scale, norm(x));
  for (size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_LE(std::fabs(a[i][k] - b[i][k]), 1e-12 * scale)
          << what << " [" << i << "][" << k << "] at step " << step << ": " << a[i][k] << " vs " << b[i][k];
}

class PairBatch : public ::testing::TestWithParam<Case> {};

TEST_P(PairBatch, GivesTheGeneralKernelsForcesTorquesAndSprings) {
  const Case c = GetParam();
  const Model m = batch_model(c);
  const ContactParameters cp = ContactParameters::from(m);
  ASSERT_TRUE(batch_applies(cp, NeighbourList{}));
  ASSERT_EQ(cp.options.rolling, c.fricr > 0.0);
  std::mt19937 rng(7u + static_cast<unsigned>(c.spheres) + static_cast<unsigned>(10 * c.fric));
  Particles pa = random_packing(m, c.spheres, rng);
  Domain domain;
  if (c.periodic) {
    const double side = 1e-3 * 1.6 * std::cbrt(static_cast<double>(c.spheres));
    domain.bounded = true;
    domain.lo = {0.0, 0.0, -1.0};
    domain.hi = {side, side, 1.0};
    domain.periodic = {true, true, false};
  }
  NeighbourList la;
  la.skin = 2e-4;
  la.history.rolling = cp.options.rolling;
  la.history.normal_velocity = c.law == NormalLaw::Linear;
  la.build(pa, domain, {});
  if (c.periodic) {
    int across = 0;
    for (uint8_t img : la.image) across += img != kNoImage;
    ASSERT_GT(across, 10) << "pairs across the periodic sides";
  }
  Particles pb = pa;
  NeighbourList lb = la;
  const double dt = 2e-6;
  int64_t contacts = 0, forgotten = 0;
  double rolled = 0.0;  // the largest rolling spring
  for (int step = 0; step < 40; ++step) {
    const bool energy = step % 3 == 0, record = step % 2 == 1;
    std::vector<Vec3> ra(la.pairs()), rb(lb.pairs());
    for (Particles* p : {&pa, &pb}) {
      p->f.assign(p->size(), Vec3{});
      p->t.assign(p->size(), Vec3{});
    }
    const std::vector<uint8_t> before = la.touching;
    const ForceStats sa = general_pair_forces(cp, pa, la, dt, energy, record ? ra.data() : nullptr);
    const ForceStats sb = batch_pair_forces(cp, pb, lb, dt, energy, record ? rb.data() : nullptr);
    ASSERT_EQ(sa.contacts, sb.contacts) << "step " << step;
    EXPECT_EQ(sa.deep, sb.deep) << "step " << step;
    EXPECT_NEAR(sa.elastic_energy, sb.elastic_energy, 1e-13 * std::fabs(sa.elastic_energy))
        << "step " << step;
    ASSERT_EQ(la.touching, lb.touching) << "step " << step;
    expect_same(pa.f, pb.f, "force", step);
    expect_same(pa.t, pb.t, "torque", step);
    expect_same(la.shear, lb.shear, "spring", step);
    expect_same(la.roll, lb.roll, "rolling spring", step);
    for (const Vec3& s : la.roll) rolled = std::max(rolled, norm(s));
    // The dashpot's history (vn of the last step), to rounding as the rest.
    ASSERT_EQ(la.vn_prev.size(), lb.vn_prev.size());
    double vn_scale = 0.0;
    for (double vn : la.vn_prev) vn_scale = std::max(vn_scale, std::fabs(vn));
    for (size_t k = 0; k < la.vn_prev.size(); ++k)
      ASSERT_LE(std::fabs(la.vn_prev[k] - lb.vn_prev[k]), 1e-12 * vn_scale)
          << "the dashpot's history [" << k << "] at step " << step << ": " << la.vn_prev[k] << " vs "
          << lb.vn_prev[k];
    if (record) expect_same(ra, rb, "recorded pair force", step);
    contacts += sa.contacts;
    // (a linear contact's first step apart adds its exit impulse)
    for (size_t k = 0; k < before.size(); ++k) forgotten += before[k] && !la.touching[k];
    // Both move alike (from the first's forces) and the contacts open and close.
    for (size_t i = 0; i < pa.size(); ++i) {
      const Vec3 dv = dt * pa.inv_mass[i] * pa.f[i];
      for (Particles* p : {&pa, &pb}) {
        p->v[i] += dv;
        p->x[i] += (20.0 * dt) * p->v[i];
        p->w[i] += dt * pa.inv_inertia[i] * pa.t[i];
      }
    }
  }
  // The case is what it claims: contacts in every batch fill, and some that opened.
  EXPECT_GE(contacts / 40, c.spheres / 5);
  if (c.spheres >= 300) {
    EXPECT_GT(contacts / 40, 2 * 64);  // several batches a step
  }
  EXPECT_GT(forgotten, 0);
  if (c.fricr > 0.0) {
    EXPECT_GT(rolled, 0.0) << "rolling springs carried";
  }
}

constexpr NormalLaw kLinear = NormalLaw::Linear;
INSTANTIATE_TEST_SUITE_P(
    Packings, PairBatch,
    ::testing::Values(Case{1, 0.5, 300}, Case{1, 0.0, 300}, Case{2, 0.5, 400}, Case{2, 0.0, 150},
                      Case{1, 0.5, 20}, Case{1, 0.5, 300, true}, Case{2, 0.5, 200, true},
                      Case{1, 0.5, 300, false, NormalLaw::Hertz, 0.1}, Case{1, 0.5, 300, false, kLinear},
                      Case{1, 0.0, 300, false, kLinear}, Case{1, 0.5, 300, false, kLinear, 0.05},
                      Case{2, 0.5, 400, false, kLinear, 0.05}, Case{2, 0.0, 150, false, kLinear, 0.1},
                      Case{1, 0.5, 20, false, kLinear, 0.05}, Case{2, 0.5, 200, true, kLinear, 0.05}),
    [](const ::testing::TestParamInfo<Case>& i) {
      return std::string(i.param.law == kLinear ? "linear_" : "hertz_") + "parts" +
             std::to_string(i.param.parts) + (i.param.fric > 0.0 ? "_friction" : "_frictionless") +
             (i.param.fricr > 0.0 ? "_rolling_" : "_") + std::to_string(i.param.spheres) +
             (i.param.periodic ? "_periodic" : "");
    });

TEST(PairBatch, RunsOnNoSpheres) {
  const Model m = batch_model({2, 0.5, 0});
  const ContactParameters cp = ContactParameters::from(m);
  Particles p;
  NeighbourList nl;
  nl.build(p, m.domain, {});
  const ForceStats st = batch_pair_forces(cp, p, nl, 1e-6, true, nullptr);
  EXPECT_EQ(st.contacts, 0);
  EXPECT_EQ(st.elastic_energy, 0.0);
}

TEST(PairBatch, LeavesTwistingAndCohesionToTheGeneralKernel) {
  Model m = batch_model({1, 0.5, 1});
  EXPECT_TRUE(batch_applies(ContactParameters::from(m), NeighbourList{}));
  Model rolling = m;
  rolling.de.fricr = 0.1;
  EXPECT_TRUE(batch_applies(ContactParameters::from(rolling), NeighbourList{}));
  Model linear = rolling;
  linear.de.law = NormalLaw::Linear;
  EXPECT_TRUE(batch_applies(ContactParameters::from(linear), NeighbourList{}));
  Model twisting = m;
  twisting.de.frict = 0.1;
  EXPECT_FALSE(batch_applies(ContactParameters::from(twisting), NeighbourList{}));
  NeighbourList bridged;
  bridged.extra_range = 1e-4;
  EXPECT_FALSE(batch_applies(ContactParameters::from(m), bridged));
}

}  // namespace
}  // namespace demfem
