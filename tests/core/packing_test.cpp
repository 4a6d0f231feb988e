// Checks core/src/packing.cpp: generated spheres lie inside their region
// (box or cylinder), overlap nothing (each other nor the model's spheres),
// have their radii in [RMIN, RMAX] and the density's masses, come out the
// same for a seed; a region too small is refused saying how many fitted.
#include "demfem/core/packing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "demfem/base/status.hpp"

namespace demfem {
namespace {

SphereGeneration cylinder_mould(int64_t n) {
  SphereGeneration g;
  g.part = 0;
  g.count = n;
  g.r_min = 0.8e-3;
  g.r_max = 1.2e-3;
  g.seed = 7;
  g.region.id = 1;
  g.region.shape = MeasureRegion::Shape::Cylinder;
  g.region.a = {0.01, 0.02, 0.0};
  g.region.b = {0.01, 0.02, 0.04};
  g.region.radius = 0.01;
  g.first_id = 100;
  return g;
}

void expect_clear(const Particles& p, const MeasureRegion& region) {
  for (size_t i = 0; i < p.size(); ++i) {
    // Wholly inside: the centre is inside the region shrunk by r.
    MeasureRegion shrunk = region;
    const double r = p.radius[i];
    if (region.shape == MeasureRegion::Shape::Cylinder) {
      const Vec3 e = (1.0 / norm(region.b - region.a)) * (region.b - region.a);
      shrunk.a = region.a + r * e;
      shrunk.b = region.b - r * e;
      shrunk.radius = region.radius - r;
    }
    EXPECT_TRUE(shrunk.contains(p.x[i])) << "sphere " << p.id[i];
    for (size_t j = 0; j < i; ++j)
      ASSERT_GE(norm(p.x[i] - p.x[j]), p.radius[i] + p.radius[j]) << p.id[i] << " on " << p.id[j];
  }
}

TEST(Packing, SpheresFillACylinderWithoutOverlap) {
  const SphereGeneration g = cylinder_mould(700);  // a solid fraction of 0.24
  Particles p;
  generate_spheres(g, 2650.0, p);
  ASSERT_EQ(p.size(), 700u);
  expect_clear(p, g.region);
  double volume = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.id[i], 100 + static_cast<int64_t>(i));
    EXPECT_GE(p.radius[i], g.r_min);
    EXPECT_LE(p.radius[i], g.r_max);
    const double v = 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
    EXPECT_NEAR(p.mass(i), 2650.0 * v, 1e-12 * 2650.0 * v);
    EXPECT_NEAR(p.inertia(i), 0.4 * p.mass(i) * p.radius[i] * p.radius[i], 1e-12 * p.inertia(i));
    volume += v;
  }
  EXPECT_GT(volume / g.region.volume(), 0.2);
  // The radii spread over the interval (uniform: mean in the middle).
  double mean = 0.0;
  for (double r : p.radius) mean += r / static_cast<double>(p.size());
  EXPECT_NEAR(mean, 1.0e-3, 0.03e-3);
}

TEST(Packing, TheSameSeedGivesTheSameBitsAndTheModelsSpheresAreAvoided) {
  const SphereGeneration g = cylinder_mould(300);
  Particles a, b;
  generate_spheres(g, 2650.0, a);
  generate_spheres(g, 2650.0, b);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.x[i][k], b.x[i][k]);
  EXPECT_EQ(a.radius, b.radius);
  SphereGeneration other = g;
  other.seed = 8;
  Particles c;
  generate_spheres(other, 2650.0, c);
  EXPECT_NE(a.x[0].x, c.x[0].x);
  // A big sphere already in the model, in the middle of the mould.
  Particles d;
  d.add(1, 0, 5e-3, 1.0, 0.0, {0.01, 0.02, 0.02});
  generate_spheres(g, 2650.0, d);
  for (size_t i = 1; i < d.size(); ++i) EXPECT_GE(norm(d.x[i] - d.x[0]), d.radius[i] + d.radius[0]);
}

TEST(Packing, ABoxIsFilledToo) {
  SphereGeneration g = cylinder_mould(200);
  g.region.shape = MeasureRegion::Shape::Box;
  g.region.a = {0, 0, 0};
  g.region.b = {0.02, 0.01, 0.03};
  Particles p;
  generate_spheres(g, 2650.0, p);
  ASSERT_EQ(p.size(), 200u);
  for (size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p.x[i][k] - p.radius[i], 0.0);
      EXPECT_LE(p.x[i][k] + p.radius[i], g.region.b[k]);
    }
  expect_clear(p, g.region);
}

TEST(Packing, WhatCannotFitIsRefusedSayingHowManyDid) {
  SphereGeneration g = cylinder_mould(4000);  // a solid fraction of 1.4
  Particles p;
  try {
    generate_spheres(g, 2650.0, p);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("of the N = 4000 spheres fitted in region 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("*DEMFEM_RADIUS_EXPANSION"), std::string::npos) << msg;
  }
  g = cylinder_mould(10);
  g.r_max = 0.5e-3;  // below RMIN
  EXPECT_EQ(g.check()->field, "RMAX");
  g = cylinder_mould(10);
  g.r_max = g.r_min = 0.011;  // wider than the mould
  EXPECT_EQ(g.check()->field, "RMAX");
  g = cylinder_mould(0);
  EXPECT_EQ(g.check()->field, "N");
}

}  // namespace
}  // namespace demfem
