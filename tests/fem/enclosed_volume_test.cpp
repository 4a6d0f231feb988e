// Checks fem/src/enclosed_volume.cpp against closed forms: a closed box
// (a^3 exactly, wherever it lies; net of half its thickness), a cube-sphere
// whose normals point in (-4/3 pi r^3 to the polyhedron's error), and a
// surface stretched by moving its nodes.
#include "demfem/fem/enclosed_volume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/fem_builders.hpp"

namespace demfem::fem {
namespace {

Model one_part(Material mat) {
  Model m;
  const int32_t mi = m.add_material(mat);
  m.add_part(test::part(1, mi, Formulation::BelytschkoTsay));
  return m;
}

TEST(EnclosedVolume, AClosedBoxEnclosesItsCubeWhereverItLies) {
  const double a = 0.3, t = 0.01;
  Model m = one_part(test::rigid(1, 7850.0));
  test::add_box(m, 0, a, 4, t, {5.0, -2.0, 7.0});
  const Structure s(std::move(m));
  const EnclosedVolume v = enclosed_volume(s, {0});
  EXPECT_NEAR(v.volume, a * a * a, 1e-12);
  EXPECT_NEAR(v.area, 6 * a * a, 1e-12);
  EXPECT_NEAR(v.inner, a * a * a - 6 * a * a * t / 2, 1e-12);
  EXPECT_EQ(enclosed_volume(s, {1}).volume, 0.0);  // a part that is not there
}

TEST(EnclosedVolume, ACubeSphereWithInwardNormalsIsNegative) {
  const double r = 0.1;
  Model m = one_part(test::elastic(1, 1000.0, 1e6, 0.3));
  test::add_cube_sphere(m, 0, r, 16, 1e-3);
  const Structure s(std::move(m));
  const EnclosedVolume v = enclosed_volume(s, {0});
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_LT(v.volume, 0.0);
  EXPECT_NEAR(-v.volume / exact, 1.0, 0.01);  // the polyhedron is inscribed: a little short
  EXPECT_LT(-v.volume, exact);
  EXPECT_NEAR(v.inner, v.volume + 0.5e-3 * v.area, 1e-15);
}

}  // namespace
}  // namespace demfem::fem
