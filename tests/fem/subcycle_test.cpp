// Checks fem/src/structure_subcycle.cpp (*CONTROL_SUBCYCLE): the interval
// it picks, and that a membrane whose forces are updated every n steps
// vibrates at the frequency, keeps the amplitude and settles to the
// equilibrium of the membrane updated every step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include "demfem/fem/structure.hpp"
#include "support/fem_builders.hpp"

namespace demfem {
namespace {

using fem::Formulation;
using fem::Structure;

constexpr double kSide = 1.0, kThickness = 1e-3, kDensity = 1000.0, kYoungs = 1e6, kPoisson = 0.3;
constexpr int kCells = 8;

// A square membrane, its edge nodes fixed, with subcycling ratio K.
fem::Model drum(int64_t ratio) {
  fem::Model m;
  const int32_t mat = m.add_material(test::elastic(1, kDensity, kYoungs, kPoisson));
  const int32_t part = m.add_part(test::part(1, mat, Formulation::Membrane));
  const test::Grid g = test::add_plate(m, part, kSide, kSide, kCells, kCells, kThickness);
  for (int j = 0; j <= kCells; ++j)
    for (int i = 0; i <= kCells; ++i)
      if (i == 0 || j == 0 || i == kCells || j == kCells) m.constraints.push_back({g.at(i, j), 7u});
  m.subcycle.ratio = ratio;
  return m;
}

int32_t centre_node() { return test::Grid{kCells, kCells, 0}.at(kCells / 2, kCells / 2); }

TEST(Subcycle, IntervalIsThePowerOfTwoWithinTheMembranesStableStep) {
  for (const auto& [ratio, fraction, expected] :
       {std::tuple{16, 0.2, 4}, std::tuple{16, 0.05, 16}, std::tuple{2, 0.05, 2}, std::tuple{16, 1.0, 1},
        std::tuple{16, 0.6, 1}, std::tuple{1, 0.05, 1}, std::tuple{1024, 0.001, 512}}) {
    Structure s(drum(ratio));
    s.set_time_step(fraction * s.stable_time_step());
    ASSERT_EQ(s.step(), Status::Ok);
    EXPECT_EQ(s.membrane_substeps(), expected)
        << "K " << ratio << ", dt = " << fraction << " of the stable step";
  }
}

// Stretched in its plane by 1 % and released with the velocity of its
// fundamental mode, undamped: the centre's height over 6 periods of the
// mode (frequency sqrt(2) pi c / L, c the membrane wave speed of the
// tension, about 2 % lower on this mesh).
struct Trace {
  std::vector<double> t, z;
};
Trace vibrate(int64_t ratio, double dt_fraction, int periods) {
  Structure s(drum(ratio));
  const std::vector<Vec3> x0 = s.positions();
  const double stretch = 1.01, speed = 0.05;
  for (size_t i = 0; i < x0.size(); ++i) {
    const Vec3 x{stretch * x0[i].x, stretch * x0[i].y, 0.0};
    const double shape =
        std::sin(std::numbers::pi * x0[i].x / kSide) * std::sin(std::numbers::pi * x0[i].y / kSide);
    s.drive_node(i, x, {0.0, 0.0, speed * shape});
  }
  EXPECT_EQ(s.compute_forces(), Status::Ok);
  // Biaxial tension of a 1 % stretch: E (eps + 1/2 eps^2) / (1 - nu) per area, times t.
  const double eps = stretch - 1.0;
  const double tension = kYoungs / (1.0 - kPoisson) * (eps + 0.5 * eps * eps) * kThickness;
  const double c = std::sqrt(tension / (kDensity * kThickness));
  const double omega = std::sqrt(2.0) * std::numbers::pi * c / (stretch * kSide);
  s.set_time_step(dt_fraction * s.stable_time_step());
  Trace tr;
  const double end = periods * 2.0 * std::numbers::pi / omega;
  while (s.time() < end) {
    EXPECT_EQ(s.step(), Status::Ok);
    tr.t.push_back(s.time());
    tr.z.push_back(s.positions()[static_cast<size_t>(centre_node())].z);
  }
  return tr;
}

// The mean period from the upward zero crossings, the largest height in
// the first half period and in the half period after the last upward
// crossing (at `lag`: the two peaks lie `lag` apart).
struct Swing {
  double period = 0.0, first = 0.0, last = 0.0, lag = 0.0;
};
Swing swing(const Trace& tr) {
  std::vector<double> up;
  for (size_t k = 1; k < tr.z.size(); ++k)
    if (tr.z[k - 1] < 0.0 && tr.z[k] >= 0.0)
      up.push_back(tr.t[k - 1] + (tr.t[k] - tr.t[k - 1]) * (-tr.z[k - 1]) / (tr.z[k] - tr.z[k - 1]));
  Swing s;
  if (up.size() < 3) return s;
  s.period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  s.lag = up.back();
  for (size_t k = 0; k < tr.z.size(); ++k) {
    if (tr.t[k] < 0.5 * s.period) s.first = std::max(s.first, tr.z[k]);
    if (tr.t[k] > s.lag && tr.t[k] < s.lag + 0.5 * s.period) s.last = std::max(s.last, tr.z[k]);
  }
  return s;
}

TEST(Subcycle, DrumVibratesAtTheFrequencyAndAmplitudeOfEveryStep) {
  // dt a twentieth of the stable step: intervals of 16 steps (0.8 of it).
  const int periods = 6;
  const double fraction = 0.05;
  const Swing every = swing(vibrate(1, fraction, periods));
  const Swing sub = swing(vibrate(16, fraction, periods));
  ASSERT_GT(every.period, 0.0);
  ASSERT_GT(sub.period, 0.0);
  EXPECT_NEAR(sub.period, every.period, 5e-3 * every.period);
  EXPECT_NEAR(sub.first, every.first, 5e-3 * every.first);
  // The amplitude decays by the scheme's own damping, omega dt / 4 of
  // critical (2 % over these 6 periods at omega dt = 3e-3: the update's
  // energy factor 1 - (omega n dt)^2 / (2 n) per interval, within 5 %);
  // the every-step drum keeps its amplitude.
  EXPECT_NEAR(every.last, every.first, 2e-3 * every.first);
  Structure probe(drum(16));
  const double dt = fraction * probe.stable_time_step();
  const double omega = 2.0 * std::numbers::pi / sub.period;
  const double decrement = std::log((every.last / every.first) / (sub.last / sub.first));
  const double expected = 0.25 * omega * dt * omega * sub.lag;
  EXPECT_NEAR(decrement, expected, 0.05 * expected) << "omega dt = " << omega * dt;
}

// The stiffest mode, at an interval near its stable limit: the in-plane
// mode with neighbouring nodes moving against each other (omega_max h about
// 1.3 at 16 steps of a twentieth of the stable step). The update damps it
// (amplification 1 - (omega h)^2 / (2 n) per interval); held from the
// interval's start instead of half an interval ahead, it would grow by
// 1 + (omega h)^2 (n - 1) / (2 n) per interval (model.hpp).
double fastest_node_after(int64_t ratio, int steps) {
  Structure s(drum(ratio));
  const std::vector<Vec3> x0 = s.positions();
  const test::Grid g{kCells, kCells, 0};
  for (int j = 1; j < kCells; ++j)
    for (int i = 1; i < kCells; ++i) {
      const size_t n = static_cast<size_t>(g.at(i, j));
      s.drive_node(n, x0[n], {(i + j) % 2 ? 0.01 : -0.01, 0.0, 0.0});
    }
  EXPECT_EQ(s.compute_forces(), Status::Ok);
  s.set_time_step(0.05 * s.stable_time_step());
  double fastest = 0.0;
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(s.step(), Status::Ok);
    if (k >= steps - 400)
      for (const Vec3& v : s.velocities()) fastest = std::max(fastest, norm(v));
  }
  return fastest;
}

TEST(Subcycle, StiffestModeIsDampedNotAmplified) {
  const double every = fastest_node_after(1, 8000), sub = fastest_node_after(16, 8000);
  EXPECT_GT(every, 0.005);  // every step: undamped, it goes on
  EXPECT_LT(sub, 0.5 * every);
}

// Under a pressure and mass-proportional damping, the drum settles where
// the every-step drum settles: at rest the predicted positions are the
// positions and the forces the same.
double settled_height(int64_t ratio) {
  fem::Model m = drum(ratio);
  for (size_t k = 0; k < m.blocks[0].size(); ++k) {
    fem::SegmentPressure sp;
    sp.node = m.blocks[0].node[k];
    sp.scale = -5.0;  // against the normal's minus: pushes up (+z)
    m.pressures.push_back(sp);
  }
  m.damping.value = 10.0;
  Structure s(std::move(m));
  s.set_time_step(0.05 * s.stable_time_step());
  for (int k = 0; k < 60000; ++k) EXPECT_EQ(s.step(), Status::Ok);
  return s.positions()[static_cast<size_t>(centre_node())].z;
}

TEST(Subcycle, PressedDrumSettlesWhereTheEveryStepDrumSettles) {
  const double every = settled_height(1), sub = settled_height(16);
  ASSERT_GT(every, 1e-3);
  EXPECT_NEAR(sub, every, 1e-6 * every);
}

}  // namespace
}  // namespace demfem
