// The pre-notched plate of Duran 50 glass of seed 000 (rho 2235 kg/m^3,
// E 65 GPa, nu 0.2, G_c 204 J/m^2) under tension, as one layer of bonded
// spheres (*DEFINE_DE_HBOND, IDIM 2, a plate 1 mm thick):
// - a plate 60 mm wide and 58 mm high with a notch of 10 mm cut from the
//   middle of its left edge by a pre-crack (no bond crosses it), pulled
//   apart at its top and bottom rows while straining uniformly (every
//   sphere starts at the velocity of the uniform strain rate, so no wave
//   runs from the grips: quasi-static until the crack starts);
//   the grips stop when the first bond breaks (fixed grips: the crack runs
//   on the energy stored, as under a slow load);
// - the crack starts at the notch's tip, runs across the 50 mm ligament
//   below the Rayleigh wave speed (plane stress, c_R = c_s (0.862 + 1.14
//   nu) / (1 + nu) = 3162 m/s), and the energy the broken bonds released
//   (the fracture energy) converges as r halves from 0.5 to 0.125 mm (the
//   seed's Cases I-III: 10.2, 10.7, 11.1 mJ; crack speeds 2012, 2058,
//   2028 m/s), above what a straight crack costs and below 1.5 times it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "demfem/core/simulation.hpp"
#include "support/builders.hpp"
#include "support/hex_layer.hpp"

namespace demfem {
namespace {

constexpr double kRho = 2235.0, kE = 65e9, kNu = 0.2, kGc = 204.0;
constexpr double kWidth = 60e-3, kHeight = 57.7e-3, kNotch = 10e-3, kThick = 1e-3;

double rayleigh_speed() {
  const double cs = std::sqrt(kE / (2.0 * (1.0 + kNu)) / kRho);
  return cs * (0.862 + 1.14 * kNu) / (1.0 + kNu);
}

struct PlateResult {
  size_t spheres = 0, bonds = 0;
  double energy = 0.0;                  // released by the broken bonds [J]
  double speed = 0.0;                   // of the crack tip over the middle 60 % of the ligament [m/s]
  double first_x = 0.0, first_y = 0.0;  // where the first bond broke
  double start_time = 0.0, end_time = 0.0;
};

PlateResult notched_plate(double r) {
  const int columns = static_cast<int>(std::lround(kWidth / (2 * r)));
  const int rows = static_cast<int>(std::lround(kHeight / (std::sqrt(3.0) * r))) + 1;
  const std::vector<Vec3> at = test::hex_layer(columns, rows, r);
  const double top = at.back().y, middle = 0.5 * top;
  Model m = test::one_material(kRho, kE, kNu);
  BondDefinition def;
  def.law = BondDefinition::Law::Moduli;
  def.parts = {0};
  def.dim = 2;
  def.thick = kThick;
  def.pack = test::hex_area_fraction();
  def.frgk = def.frgs = kGc;
  // The notch: a pre-crack across the plate's thickness along y = middle,
  // between two rows of spheres, from outside the left edge to x = notch.
  const double z = kThick;
  def.precrack.push_back({Vec3{-r, middle, -z}, Vec3{kNotch, middle, -z}, Vec3{kNotch, middle, z}});
  def.precrack.push_back({Vec3{-r, middle, -z}, Vec3{kNotch, middle, z}, Vec3{-r, middle, z}});
  m.bonds.push_back(def);
  TimeControl time;
  time.end_time = 1.0;
  // The grips: the two rows at the top and bottom, pulled apart at v_grip
  // each; every sphere starts at the uniform strain rate's velocity.
  const double v_grip = 0.5, rate = v_grip / middle;
  const double mass = kRho * test::hex_cell_area(r) * kThick;
  Particles p;
  std::vector<int> grip(at.size() + 1, 0);
  for (size_t i = 0; i < at.size(); ++i) {
    const double dy = at[i].y - middle, dx = at[i].x - 0.5 * kWidth;
    p.add(static_cast<int64_t>(i + 1), 0, r, mass, 0.4 * mass * r * r, at[i],
          {-kNu * rate * dx, rate * dy, 0});
    if (at[i].y < 1.5 * r) grip[i + 1] = -1;
    if (at[i].y > top - 1.5 * r) grip[i + 1] = 1;
  }
  Simulation sim(m, p, {}, time);
  PlateResult out;
  out.spheres = sim.size();
  out.bonds = sim.bonds().size();
  // The crack tip: the farthest broken bond along x, against time.
  std::vector<double> tip_t, tip_x;
  const double tip_end = kWidth - 4 * r;
  double tip = 0.0;
  while (sim.time() < 200e-6 && tip < tip_end) {
    // The grips drift at v_grip along y (the leapfrog's half-step velocity:
    // set_velocity takes v(t), half a kick of the present force earlier),
    // free along x.
    const Particles& s = sim.particles();
    for (size_t i = 0; i < sim.size(); ++i) {
      const int g = grip[static_cast<size_t>(s.id[i])];
      if (g == 0) continue;
      const Vec3 half_kick = (0.5 * sim.dt() * s.inv_mass[i]) * s.f[i];
      const double v = out.start_time == 0.0 ? v_grip : 0.0;
      sim.set_velocity(i, {s.v[i].x + half_kick.x, g * v - half_kick.y, 0.0});
    }
    const int64_t broken = sim.bonds().stats().broken;
    EXPECT_EQ(sim.step(), Status::Ok);
    if (sim.bonds().stats().broken == broken) continue;
    const Bonds& b = sim.bonds();
    for (size_t k = 0; k < b.size(); ++k) {
      if (b.broken()[k] != 1) continue;
      const Vec3 mid = 0.5 * (sim.particles().x[b.a()[k]] + sim.particles().x[b.b()[k]]);
      if (out.start_time == 0.0 && broken == 0) out.first_x = mid.x, out.first_y = mid.y;
      tip = std::max(tip, mid.x);
    }
    if (out.start_time == 0.0) out.start_time = sim.time();
    tip_t.push_back(sim.time());
    tip_x.push_back(tip);
  }
  out.end_time = sim.time();
  // Let the halves fly apart a little so that the last bonds go.
  for (int k = 0; k < 200; ++k) EXPECT_EQ(sim.step(), Status::Ok);
  out.energy = sim.bonds().stats().released_energy;
  // Least-squares speed over the middle 60 % of the ligament.
  const double lig = kWidth - kNotch;
  double st = 0, sx = 0, stt = 0, stx = 0;
  int n = 0;
  for (size_t k = 0; k < tip_t.size(); ++k)
    if (tip_x[k] > kNotch + 0.2 * lig && tip_x[k] < kNotch + 0.8 * lig) {
      st += tip_t[k], sx += tip_x[k], stt += tip_t[k] * tip_t[k], stx += tip_t[k] * tip_x[k];
      ++n;
    }
  if (n > 2) out.speed = (n * stx - st * sx) / (n * stt - st * st);
  std::printf(
      "r = %.3g mm: %zu spheres, %zu bonds; crack from (%.2f, %.2f) mm at %.2f us, to the edge at %.2f us; "
      "speed %.0f m/s (c_R %.0f); fracture energy %.2f mJ (G_c t L = %.2f)\n",
      r * 1e3, out.spheres, out.bonds, out.first_x * 1e3, out.first_y * 1e3, out.start_time * 1e6,
      out.end_time * 1e6, out.speed, rayleigh_speed(), out.energy * 1e3, kGc * kThick * lig * 1e3);
  return out;
}

// A straight crack along the rows breaks the two bonds per 2 r of ligament
// that cross it, each at its critical energy G_c / C (C = 1.10 / (r t) for
// this lattice against the 1 / (r t) crossing a row): 0.907 G_c t L. What
// the broken bonds release beyond that is the crack's roughness and its
// branches, fed by the energy stored beyond G_c before the first bond at
// the notch's tip breaks.
void expect_plate(const PlateResult& res, double r) {
  const double middle = 0.5 * (std::round(kHeight / (std::sqrt(3.0) * r))) * std::sqrt(3.0) * r;
  EXPECT_NEAR(res.first_x, kNotch, 4 * r);  // at the notch's tip
  EXPECT_NEAR(res.first_y, middle, 2 * r);
  EXPECT_GT(res.speed, 0.3 * rayleigh_speed());
  EXPECT_LT(res.speed, rayleigh_speed());
  const double straight = 0.907 * kGc * kThick * (kWidth - kNotch);
  EXPECT_GT(res.energy, straight);
  EXPECT_LT(res.energy, 1.5 * straight);
}

TEST(NotchedPlate, CracksFromTheNotchBelowTheRayleighSpeedWithAConvergingFractureEnergy) {
  // The seed's three sizes (4000, 16000 and 64000 spheres there).
  const double radii[3] = {0.5e-3, 0.25e-3, 0.125e-3};
  PlateResult res[3];
  for (int k = 0; k < 3; ++k) {
    res[k] = notched_plate(radii[k]);
    expect_plate(res[k], radii[k]);
  }
  // Converging: each halving of r changes the energy by less than the one
  // before, and the last by under 3 % (the seed's: 4.9 % and 3.7 %).
  const double d1 = std::abs(res[1].energy - res[0].energy), d2 = std::abs(res[2].energy - res[1].energy);
  EXPECT_LT(d2, d1);
  EXPECT_LT(d2, 0.03 * res[1].energy);
  // And the crack speed with it, within 2 %.
  EXPECT_NEAR(res[2].speed, res[1].speed, 0.02 * res[1].speed);
}

}  // namespace
}  // namespace demfem
