// A drop hammer's blow as the pile example deals it (examples/pile/drive_small.k),
// through a deck and the World: a rigid ram (*PART_INERTIA) at v0 on a
// compression-only cushion (*ELEMENT_DISCRETE, *MAT_SPRING_NONLINEAR_ELASTIC)
// on a free rigid pile, no gravity, no soil. Two masses on a spring that
// only pushes: the head force is F = v0 sqrt(k m*) sin(t sqrt(k / m*)),
// m* = M m / (M + m), for half a period, then the cushion lets go with the
// pile at 2 M v0 / (M + m) and the ram at (M - m) v0 / (M + m) (an elastic
// collision), the energy of the blow all in the pile and the ram again.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "demfem/io/deck.hpp"
#include "demfem/world/world.hpp"

namespace demfem {
namespace {

constexpr double kRam = 0.05, kPile = 0.034, kV0 = 0.44, kK = 4.9e5;

// Pile (part 1) and ram (part 2): each one rigid quad with its mass given,
// x, y and the rotations held; four springs of K / 4 from the pile's
// corners to the ram's, 5 mm above.
std::string blow_deck(double end) {
  std::ostringstream d;
  d.precision(10);
  // A comma: free format. The step is the cushion's own (a spring that
  // only pushes takes a contact's: its half period in 20, times TSSFAC).
  d << "*KEYWORD\n*CONTROL_TERMINATION\n" << end << ",\n*DATABASE_GLSTAT\n1e-5\n";
  d << "*MAT_RIGID\n1,7850.0,2.0e11,0.3\n1,4,7\n*SECTION_SHELL\n1,2\n0.001\n";
  const double i = 1e-6;
  for (int p = 1; p <= 2; ++p) {
    const double z = p == 1 ? 0.0 : 0.005, m = p == 1 ? kPile : kRam;
    d << "*PART_INERTIA\nbody" << p << "\n"
      << p << ",1,1\n0,0," << z << "," << m << "\n"
      << i << ",0,0," << i << ",0," << i << "\n0,0," << (p == 2 ? -kV0 : 0.0) << ",0,0,0\n";
  }
  d << "*NODE\n";
  const double h = 0.004, c[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  for (int p = 0; p < 2; ++p)
    for (int k = 0; k < 4; ++k)
      d << 10 * (p + 1) + k << "," << c[k][0] << "," << c[k][1] << "," << 0.005 * p << "\n";
  d << "*ELEMENT_SHELL\n1,1,10,11,12,13\n2,2,20,21,22,23\n";
  d << "*SECTION_DISCRETE\n3\n*PART\ncushion\n3,3,3\n*MAT_SPRING_NONLINEAR_ELASTIC\n3,5\n";
  d << "*DEFINE_CURVE\n5\n-1.0," << -kK / 4 << "\n0.0,0.0\n1.0,0.0\n*ELEMENT_DISCRETE\n";
  for (int k = 0; k < 4; ++k) d << 100 + k << ",3," << 10 + k << "," << 20 + k << "\n";
  d << "*END\n";
  return d.str();
}

TEST(PileBlow, RamOnACushionPushesAFreePileAsTwoMassesOnASpring) {
  const double m_eff = kRam * kPile / (kRam + kPile), w = std::sqrt(kK / m_eff);
  const double contact = 3.14159265358979323846 / w, f_peak = kV0 * std::sqrt(kK * m_eff);
  world::World world(io::parse_deck(blow_deck(2.0 * contact), "blow.k"));
  const fem::Structure& s = *world.fem();
  ASSERT_EQ(s.rigid_bodies().size(), 2u);
  ASSERT_EQ(s.discretes().size(), 4u);
  const double e0 = 0.5 * kRam * kV0 * kV0;
  double peak = 0.0, t_end = 0.0, last = -1.0, worst = 0.0;
  while (world.time() < 1.5 * contact) {
    ASSERT_EQ(world.step(), Status::Ok) << world.last_error();
    double head = 0.0, stretch = 0.0;  // the cushion's compression force; a spring's elongation
    for (size_t k = 0; k < 4; ++k)
      head -= s.discretes().force(k, s.positions().data(), s.velocities().data(), &stretch);
    peak = std::max(peak, head);
    // The contact ends where the cushion is back at its length (the force,
    // clamped at zero in tension, does not cross zero).
    if (t_end == 0.0 && last < 0.0 && stretch >= 0.0 && peak > 0.0)
      t_end = world.time() - s.dt() * stretch / (stretch - last);
    last = stretch;
    const fem::FemEnergies e = s.energies();
    worst = std::max(worst, std::abs(e.internal + e.kinetic - e.external - e0) / e0);
  }
  const double v_pile = s.rigid_bodies()[0].velocity().z, v_ram = s.rigid_bodies()[1].velocity().z;
  std::printf(
      "blow: peak %.4g N (solution %.4g N, %+.2f %%), contact %.4g ms (%.4g ms, %+.2f %%), pile %.4g m/s "
      "(%.4g), ram %.4g m/s (%.4g), energy within %.2e\n",
      peak, f_peak, 100.0 * (peak / f_peak - 1.0), 1e3 * t_end, 1e3 * contact,
      100.0 * (t_end / contact - 1.0), v_pile, -2.0 * kRam * kV0 / (kRam + kPile), v_ram,
      -(kRam - kPile) * kV0 / (kRam + kPile), worst);
  // At that step (the contact in about 25) the discrete blow is within 1 %
  // of the continuous one. (At the springs' stable step alone, a fifth of
  // the contact, the blow came out 65 % too strong and 80 % of its energy
  // from nowhere: a compression-only spring begins and ends within a step.)
  EXPECT_LT(s.dt(), contact / 20.0);
  EXPECT_NEAR(peak / f_peak, 1.0, 0.01);
  EXPECT_NEAR(t_end / contact, 1.0, 0.01);
  EXPECT_NEAR(v_pile / (-2.0 * kRam * kV0 / (kRam + kPile)), 1.0, 0.01);
  EXPECT_NEAR(v_ram / (-(kRam - kPile) * kV0 / (kRam + kPile)), 1.0, 0.02);
  EXPECT_LT(worst, 0.01);
  // The momentum of the blow is kept exactly: the cushion's forces are equal and opposite.
  EXPECT_NEAR(kRam * v_ram + kPile * v_pile, -kRam * kV0, 1e-12 * kRam * kV0);
}

}  // namespace
}  // namespace demfem
