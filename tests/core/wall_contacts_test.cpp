// Checks core/src/wall_contacts.cpp: candidate selection and history.
#include "demfem/core/wall_contacts.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "support/builders.hpp"

namespace demfem {
namespace {

constexpr double kR = 1e-3, kReach = 2e-4;
// Every sphere's half skin, kReach / 2: a wall is a candidate within r + kReach.
std::vector<double> halves(const Particles& p) { return std::vector<double>(p.size(), 0.5 * kReach); }

PlanarWall floor_wall() {
  PlanarWall w;
  w.point = {0, 0, 0};
  w.normal = {0, 0, 1};
  return w;
}

PlanarWall side_wall() {  // x = 0, spheres on +x
  PlanarWall w;
  w.point = {0, 0, 0};
  w.normal = {1, 0, 0};
  return w;
}

// Returns the candidate index of (wall, node id), or -1.
int find(const WallContacts& wc, const Particles& p, uint16_t wall, int64_t id) {
  for (size_t c = 0; c < wc.size(); ++c)
    if (wc.wall[c] == wall && p.id[wc.sphere[c]] == id) return static_cast<int>(c);
  return -1;
}

Particles spheres(const Model& m) {
  Particles p;
  test::add_sphere(p, m, 10, kR, {0.01, 0, 0.5 * kR});      // overlaps the floor
  test::add_sphere(p, m, 11, kR, {0.02, 0, 1.1 * kR});      // within reach of the floor
  test::add_sphere(p, m, 12, kR, {0.03, 0, 1.3 * kR});      // beyond reach
  test::add_sphere(p, m, 13, kR, {0.5 * kR, 0, 0.5 * kR});  // in the corner: both walls
  return p;
}

TEST(WallContacts, CandidatesWithinRadiusPlusReach) {
  const Model m = test::one_material(2500, 1e7, 0.3);
  const Particles p = spheres(m);
  WallContacts wc;
  wc.build(p, {floor_wall()}, halves(p), {}, 0);
  EXPECT_EQ(wc.size(), 3u);
  EXPECT_GE(find(wc, p, 0, 10), 0);
  EXPECT_GE(find(wc, p, 0, 11), 0);
  EXPECT_EQ(find(wc, p, 0, 12), -1);
  EXPECT_GE(find(wc, p, 0, 13), 0);
  EXPECT_TRUE(std::all_of(wc.touching.begin(), wc.touching.end(), [](uint8_t t) { return t == 0; }));
  EXPECT_EQ(wc.shear.size(), wc.size());
}

TEST(WallContacts, TwoWallsAndAscendingSpheres) {
  const Model m = test::one_material(2500, 1e7, 0.3);
  const Particles p = spheres(m);
  WallContacts wc;
  wc.build(p, {floor_wall(), side_wall()}, halves(p), {}, 0);
  EXPECT_EQ(wc.size(), 4u);
  EXPECT_GE(find(wc, p, 0, 13), 0);
  EXPECT_GE(find(wc, p, 1, 13), 0);
  EXPECT_EQ(find(wc, p, 1, 10), -1);  // 10 mm from the side wall
  EXPECT_TRUE(std::is_sorted(wc.sphere.begin(), wc.sphere.end()));
}

TEST(WallContacts, NodeListRestrictsTheWall) {
  const Model m = test::one_material(2500, 1e7, 0.3);
  const Particles p = spheres(m);
  PlanarWall w = floor_wall();
  w.nodes = {11, 99};
  WallContacts wc;
  wc.build(p, {w}, halves(p), {}, 0);
  ASSERT_EQ(wc.size(), 1u);
  EXPECT_EQ(p.id[wc.sphere[0]], 11);
}

TEST(WallContacts, HistoryCarriedAcrossRebuildAndPermutation) {
  const Model m = test::one_material(2500, 1e7, 0.3);
  Particles p = spheres(m);
  const std::vector<PlanarWall> walls{floor_wall(), side_wall()};
  WallContacts wc;
  wc.rolling = wc.twisting = true;
  wc.build(p, walls, halves(p), {}, 0);
  const int c10 = find(wc, p, 0, 10), c13 = find(wc, p, 1, 13);
  ASSERT_GE(c10, 0);
  ASSERT_GE(c13, 0);
  wc.touching[c10] = 1;
  wc.shear[c10] = {1, 2, 3};
  wc.roll[c10] = {4, 5, 6};
  wc.twist[c10] = 7;
  wc.touching[c13] = 1;
  wc.shear[c13] = {-1, 0, 0};

  // plain rebuild
  wc.build(p, walls, halves(p), {}, p.size());
  int k = find(wc, p, 0, 10);
  ASSERT_GE(k, 0);
  EXPECT_EQ(wc.touching[k], 1);
  EXPECT_EQ(wc.shear[k].y, 2.0);
  EXPECT_EQ(wc.roll[k].z, 6.0);
  EXPECT_EQ(wc.twist[k], 7.0);

  // reverse the spheres
  const std::vector<uint32_t> order{3, 2, 1, 0};
  p.permute(order);
  wc.build(p, walls, halves(p), order, p.size());
  k = find(wc, p, 0, 10);
  ASSERT_GE(k, 0);
  EXPECT_EQ(wc.touching[k], 1);
  EXPECT_EQ(wc.shear[k].z, 3.0);
  EXPECT_EQ(wc.twist[k], 7.0);
  k = find(wc, p, 1, 13);
  ASSERT_GE(k, 0);
  EXPECT_EQ(wc.shear[k].x, -1.0);
  // the same sphere against the other wall kept no history
  k = find(wc, p, 0, 13);
  ASSERT_GE(k, 0);
  EXPECT_EQ(wc.touching[k], 0);
  EXPECT_EQ(norm2(wc.shear[k]), 0.0);
  // nor did 11, never touching
  k = find(wc, p, 0, 11);
  ASSERT_GE(k, 0);
  EXPECT_EQ(wc.touching[k], 0);
}

TEST(WallContacts, HistoryFollowsCompaction) {
  const Model m = test::one_material(2500, 1e7, 0.3);
  Particles p = spheres(m);
  const std::vector<PlanarWall> walls{floor_wall()};
  WallContacts wc;
  wc.build(p, walls, halves(p), {}, 0);
  const int c = find(wc, p, 0, 13);
  ASSERT_GE(c, 0);
  wc.touching[c] = 1;
  wc.shear[c] = {0, 8, 0};
  // remove spheres 10 and 12 (local 0 and 2)
  const size_t old_n = p.size();
  p.compact({0, 1, 0, 1});
  wc.build(p, walls, halves(p), {1, 3}, old_n);
  ASSERT_EQ(p.size(), 2u);
  const int k = find(wc, p, 0, 13);
  ASSERT_GE(k, 0);
  EXPECT_EQ(wc.touching[k], 1);
  EXPECT_EQ(wc.shear[k].y, 8.0);
  EXPECT_EQ(find(wc, p, 0, 10), -1);
}

TEST(WallContacts, SphereOutOfReachLosesHistory) {
  const Model m = test::one_material(2500, 1e7, 0.3);
  Particles p = spheres(m);
  const std::vector<PlanarWall> walls{floor_wall()};
  WallContacts wc;
  wc.build(p, walls, halves(p), {}, 0);
  const int c = find(wc, p, 0, 10);
  wc.touching[c] = 1;
  wc.shear[c] = {1, 1, 1};
  p.x[0].z = 5 * kR;  // away
  wc.build(p, walls, halves(p), {}, p.size());
  EXPECT_EQ(find(wc, p, 0, 10), -1);
  p.x[0].z = 0.5 * kR;  // back
  wc.build(p, walls, halves(p), {}, p.size());
  const int k = find(wc, p, 0, 10);
  ASSERT_GE(k, 0);
  EXPECT_EQ(wc.touching[k], 0);
  EXPECT_EQ(norm2(wc.shear[k]), 0.0);
}

}  // namespace
}  // namespace demfem
