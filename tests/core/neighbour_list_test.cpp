// Checks core/src/neighbour_list.cpp: the cell-list search against the O(n^2)
// reference, the owner rule, periodic images, and the contact history kept
// across rebuilds, reorderings and removals.
#include "demfem/core/neighbour_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "demfem/base/status.hpp"

namespace demfem {
namespace {

using IdPair = std::pair<int64_t, int64_t>;

// n spheres with log-uniform radii in [rmin, rmin * ratio] (a few of exactly
// each end), uniform in [lo, hi), with shuffled, non-contiguous ids.
Particles random_set(size_t n, double rmin, double ratio, const Vec3& lo, const Vec3& hi, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int64_t> ids(n);
  for (size_t k = 0; k < n; ++k) ids[k] = 1000 + 7 * static_cast<int64_t>(k);
  std::shuffle(ids.begin(), ids.end(), rng);
  Particles p;
  for (size_t k = 0; k < n; ++k) {
    double r = rmin * std::pow(ratio, u(rng));
    if (k % 50 == 0) r = rmin;
    if (k % 50 == 1) r = rmin * ratio;
    Vec3 x;
    for (int a = 0; a < 3; ++a) {
      x[a] = lo[a] + u(rng) * (hi[a] - lo[a]);
      if (x[a] >= hi[a]) x[a] = lo[a];
    }
    p.add(ids[k], 0, r, 1.0, 0.0, x);
  }
  return p;
}

std::vector<IdPair> list_pairs(const NeighbourList& nl, const Particles& p) {
  std::vector<IdPair> out;
  for (size_t i = 0; i < p.size(); ++i)
    for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
      out.emplace_back(p.id[i], p.id[nl.partner[k]]);
  return out;
}

std::set<IdPair> as_set(const std::vector<IdPair>& v) { return {v.begin(), v.end()}; }

std::set<IdPair> reference(const Particles& p, const Domain& d, double range) {
  std::set<IdPair> out;
  for (const PairRef& r : brute_force_pairs(p, d, range)) out.emplace(r.owner_id, r.partner_id);
  return out;
}

// The list must equal the reference as a set, hold no duplicate, and every
// entry's periodic image must put the partner within the cut-off.
void expect_matches_reference(const Particles& p, const Domain& d, double skin, double extra) {
  NeighbourList nl;
  nl.skin = skin;
  nl.extra_range = extra;
  nl.build(p, d, {});
  ASSERT_EQ(nl.row_start.size(), p.size() + 1);
  const std::vector<IdPair> got = list_pairs(nl, p);
  const std::set<IdPair> got_set = as_set(got);
  const std::set<IdPair> want = reference(p, d, skin + extra);
  EXPECT_EQ(got.size(), got_set.size()) << "duplicate pairs in the list";
  EXPECT_GT(want.size(), p.size() / 4) << "test set too sparse to be meaningful";
  EXPECT_TRUE(got_set == want) << "list has " << got_set.size() << " pairs, reference " << want.size();
  std::vector<IdPair> missing, extra_pairs;
  std::set_difference(want.begin(), want.end(), got_set.begin(), got_set.end(), std::back_inserter(missing));
  std::set_difference(got_set.begin(), got_set.end(), want.begin(), want.end(),
                      std::back_inserter(extra_pairs));
  if (!missing.empty())
    ADD_FAILURE() << missing.size() << " missing, first (" << missing[0].first << ", " << missing[0].second
                  << ")";
  if (!extra_pairs.empty())
    ADD_FAILURE() << extra_pairs.size() << " extra, first (" << extra_pairs[0].first << ", "
                  << extra_pairs[0].second << ")";
  for (size_t i = 0; i < p.size(); ++i)
    for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      const uint32_t j = nl.partner[k];
      ASSERT_LT(nl.image[k], 27);
      const double cut = p.radius[i] + p.radius[j] + skin + extra;
      ASSERT_LT(norm(p.x[i] - (p.x[j] + nl.shift[nl.image[k]])), cut) << "wrong image for " << p.id[i];
      ASSERT_TRUE(owns(p.radius[i], p.id[i], p.radius[j], p.id[j]));
    }
}

struct Case {
  double ratio;
  size_t n;
};

// Box edge for a volume fraction of about 0.25 of spheres log-uniform in [1, ratio].
double box_edge(const Case& c) {
  const double mean_r3 =
      c.ratio == 1.0 ? 1.0 : (c.ratio * c.ratio * c.ratio - 1.0) / (3.0 * std::log(c.ratio));
  return std::cbrt(static_cast<double>(c.n) * 4.18879 * mean_r3 / 0.25);
}

class NeighbourListRandom : public ::testing::TestWithParam<Case> {};

TEST_P(NeighbourListRandom, OpenDomainMatchesBruteForce) {
  const Case c = GetParam();
  const double L = box_edge(c);
  const Particles p = random_set(c.n, 1.0, c.ratio, {-L, 0, 3}, {0, L, 3 + L}, 11);
  expect_matches_reference(p, Domain{}, 0.2, 0.0);
}

TEST_P(NeighbourListRandom, OpenDomainWithExtraRange) {
  const Case c = GetParam();
  const double L = box_edge(c);
  const Particles p = random_set(c.n, 1.0, c.ratio, {0, 0, 0}, {L, L, L}, 12);
  expect_matches_reference(p, Domain{}, 0.2, 0.35);
}

TEST_P(NeighbourListRandom, FullyPeriodicMatchesBruteForce) {
  const Case c = GetParam();
  const double L = std::max(box_edge(c), 3.2 * (2.0 * c.ratio + 0.2));
  Domain d;
  d.bounded = true;
  d.lo = {-0.5 * L, 1.0, 2.0};
  d.hi = {0.5 * L, 1.0 + L, 2.0 + L};
  d.periodic = {true, true, true};
  const Particles p = random_set(c.n, 1.0, c.ratio, d.lo, d.hi, 13);
  expect_matches_reference(p, d, 0.2, 0.0);
}

TEST_P(NeighbourListRandom, PartlyPeriodicMatchesBruteForce) {
  const Case c = GetParam();
  const double L = std::max(box_edge(c), 3.2 * (2.0 * c.ratio + 0.2));
  Domain d;
  d.bounded = true;
  d.lo = {0, 0, 0};
  d.hi = {L, L, L};
  d.periodic = {true, false, true};
  const Particles p = random_set(c.n, 1.0, c.ratio, d.lo, d.hi, 14);
  expect_matches_reference(p, d, 0.2, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Ratios, NeighbourListRandom,
                         ::testing::Values(Case{1.0, 1500}, Case{3.0, 1500}, Case{10.0, 1500}),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return "ratio" + std::to_string(static_cast<int>(param.param.ratio));
                         });

TEST(NeighbourList, PairAcrossThePeriodicBoundary) {
  Domain d;
  d.bounded = true;
  d.lo = {0, 0, 0};
  d.hi = {10, 10, 10};
  d.periodic = {true, false, false};
  Particles p;
  p.add(1, 0, 1.0, 1.0, 0.0, {0.5, 5, 5});
  p.add(2, 0, 1.0, 1.0, 0.0, {9.6, 5, 5});  // 0.9 apart through x = 0
  NeighbourList nl;
  nl.skin = 0.2;
  nl.build(p, d, {});
  ASSERT_EQ(nl.pairs(), 1u);
  EXPECT_EQ(nl.row_start[1], 1u);  // owned by id 1
  const Vec3 image = p.x[1] + nl.shift[nl.image[0]];
  EXPECT_NEAR(image.x, -0.4, 1e-12);
  EXPECT_NE(nl.image[0], kNoImage);
  // not periodic: no pair
  d.periodic = {false, false, false};
  nl.build(p, d, {});
  EXPECT_EQ(nl.pairs(), 0u);
}

TEST(NeighbourList, TooSmallPeriodicBoxThrows) {
  // interaction range 2 r + skin = 2.2: a box must be at least 6.6 long
  Particles p;
  p.add(1, 0, 1.0, 1.0, 0.0, {1, 1, 1});
  p.add(2, 0, 1.0, 1.0, 0.0, {3, 3, 3});
  Domain d;
  d.bounded = true;
  d.lo = {0, 0, 0};
  d.hi = {6.5, 20, 20};
  d.periodic = {true, false, false};
  NeighbourList nl;
  nl.skin = 0.2;
  try {
    nl.build(p, d, {});
    ADD_FAILURE() << "no exception for a periodic box of 6.5 < 3 * 2.2";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::TooSmallPeriodicBox);
    EXPECT_NE(std::string(e.what()).find("periodic"), std::string::npos) << e.what();
  }
  d.hi.x = 6.7;
  EXPECT_NO_THROW(nl.build(p, d, {}));
  // the largest class sets the range: a 3x larger sphere needs 3 * 6.2 = 18.6
  p.add(3, 0, 3.0, 1.0, 0.0, {4, 10, 10});
  d.hi = {18.0, 20, 20};
  EXPECT_THROW(nl.build(p, d, {}), Error);
  d.hi = {20, 20, 18.0};
  d.periodic = {false, false, true};
  EXPECT_THROW(nl.build(p, d, {}), Error);
  d.hi = {20, 20, 19.0};
  EXPECT_NO_THROW(nl.build(p, d, {}));
}

TEST(NeighbourList, SmallerSphereOwnsSoRowsStayShortAtRatio10) {
  // 8 spheres of radius 10 on a lattice of spacing 24 with spheres of radius
  // 1 on a lattice of spacing 2.1 in the gaps (none overlapping).
  Particles p;
  int64_t id = 1;
  std::vector<Vec3> big;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) big.push_back({12.0 + 24.0 * a, 12.0 + 24.0 * b, 12.0 + 24.0 * c});
  for (const Vec3& x : big) p.add(id++, 0, 10.0, 1.0, 0.0, x);
  for (double x = 1.0; x < 47.0; x += 2.1)
    for (double y = 1.0; y < 47.0; y += 2.1)
      for (double z = 1.0; z < 47.0; z += 2.1) {
        bool free = true;
        for (const Vec3& c : big) free = free && norm(Vec3{x, y, z} - c) >= 11.0;
        if (free) p.add(id++, 0, 1.0, 1.0, 0.0, {x, y, z});
      }
  ASSERT_GT(p.size(), 5000u);
  const double skin = 0.2;
  NeighbourList nl;
  nl.skin = skin;
  nl.build(p, Domain{}, {});
  // Small spheres within range of a large one: what a large sphere would own
  // without the owner rule.
  size_t near_big_max = 0;
  for (const Vec3& c : big) {
    size_t near = 0;
    for (size_t i = big.size(); i < p.size(); ++i) near += norm(p.x[i] - c) < 11.0 + skin;
    near_big_max = std::max(near_big_max, near);
  }
  ASSERT_GT(near_big_max, 20u);
  uint32_t longest = 0, longest_big = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const uint32_t len = nl.row_start[i + 1] - nl.row_start[i];
    longest = std::max(longest, len);
    if (p.radius[i] == 10.0) longest_big = std::max(longest_big, len);
  }
  EXPECT_EQ(longest_big, 0u);  // large spheres are 4 apart: no pair among them
  EXPECT_LE(longest, 8u);      // at most 6 small lattice neighbours and 2 large spheres
  EXPECT_TRUE(as_set(list_pairs(nl, p)) == reference(p, Domain{}, skin));
}

// Index of the entry for (owner id, partner id), or -1.
int64_t entry(const NeighbourList& nl, const Particles& p, int64_t a, int64_t b) {
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.id[i] != a) continue;
    for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
      if (p.id[nl.partner[k]] == b) return k;
  }
  return -1;
}

class NeighbourListHistory : public ::testing::Test {
 protected:
  void SetUp() override {
    p = random_set(400, 1.0, 3.0, {0, 0, 0}, {25, 25, 25}, 21);
    nl.skin = 0.2;
    nl.history.rolling = nl.history.twisting = true;
    nl.build(p, d, {});
    ASSERT_GT(nl.pairs(), 20u);
    // pick a pair in the middle of the list
    const size_t k = nl.pairs() / 2;
    size_t i = 0;
    while (nl.row_start[i + 1] <= k) ++i;
    owner = p.id[i];
    partner = p.id[nl.partner[k]];
    nl.touching[k] = 1;
    nl.shear[k] = {1e-6, -2e-6, 3e-6};
    nl.roll[k] = {4e-9, 0, 0};
    nl.twist[k] = 0.25;
  }

  void expect_history_kept() {
    const int64_t k = entry(nl, p, owner, partner);
    ASSERT_GE(k, 0) << "pair (" << owner << ", " << partner << ") lost";
    EXPECT_EQ(nl.touching[k], 1);
    EXPECT_EQ(nl.shear[k].x, 1e-6);
    EXPECT_EQ(nl.shear[k].y, -2e-6);
    EXPECT_EQ(nl.shear[k].z, 3e-6);
    EXPECT_EQ(nl.roll[k].x, 4e-9);
    EXPECT_EQ(nl.twist[k], 0.25);
    // and only that pair has history
    const auto live = std::count(nl.touching.begin(), nl.touching.end(), uint8_t{1});
    EXPECT_EQ(live, 1);
  }

  Particles p;
  Domain d;
  NeighbourList nl;
  int64_t owner = 0, partner = 0;
};

TEST_F(NeighbourListHistory, CarriedAcrossRebuild) {
  for (Vec3& x : p.x) x += Vec3{0.03, -0.02, 0.01};
  nl.build(p, d, {});
  expect_history_kept();
  EXPECT_EQ(nl.builds, 2);
}

TEST_F(NeighbourListHistory, CarriedAcrossPermutation) {
  std::vector<uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937 rng(5);
  std::shuffle(order.begin(), order.end(), rng);
  p.permute(order);
  nl.build(p, d, order);
  expect_history_kept();
  // and again, reversed
  std::vector<uint32_t> rev(p.size());
  std::iota(rev.begin(), rev.end(), 0u);
  std::reverse(rev.begin(), rev.end());
  p.permute(rev);
  nl.build(p, d, rev);
  expect_history_kept();
}

TEST_F(NeighbourListHistory, WrongMappingWouldLoseIt) {
  // Permuting the spheres but claiming the identity mapping must not carry
  // the history to the right pair (guards the test above against vacuity).
  std::vector<uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::reverse(order.begin(), order.end());
  p.permute(order);
  nl.build(p, d, {});
  const int64_t k = entry(nl, p, owner, partner);
  ASSERT_GE(k, 0);
  EXPECT_FALSE(nl.touching[k] == 1 && nl.shear[k].y == -2e-6);
}

TEST_F(NeighbourListHistory, CarriedAcrossRemovalOfOtherSpheres) {
  std::vector<uint8_t> keep(p.size(), 1);
  std::vector<uint32_t> old_of_new;
  for (size_t i = 0; i < p.size(); ++i) {
    if (i % 3 == 0 && p.id[i] != owner && p.id[i] != partner) keep[i] = 0;
    if (keep[i]) old_of_new.push_back(static_cast<uint32_t>(i));
  }
  p.compact(keep);
  nl.build(p, d, old_of_new);
  expect_history_kept();
}

TEST_F(NeighbourListHistory, PairOutOfRangeLosesIt) {
  size_t j = 0;
  while (p.id[j] != partner) ++j;
  const Vec3 home = p.x[j];
  p.x[j] = home + Vec3{100, 0, 0};
  nl.build(p, d, {});
  EXPECT_EQ(entry(nl, p, owner, partner), -1);
  EXPECT_EQ(std::count(nl.touching.begin(), nl.touching.end(), uint8_t{1}), 0);
  p.x[j] = home;
  nl.build(p, d, {});
  const int64_t k = entry(nl, p, owner, partner);
  ASSERT_GE(k, 0);
  EXPECT_EQ(nl.touching[k], 0);
  EXPECT_EQ(norm2(nl.shear[k]), 0.0);
  EXPECT_EQ(norm2(nl.roll[k]), 0.0);
  EXPECT_EQ(nl.twist[k], 0.0);
}

TEST_F(NeighbourListHistory, BuildCountAndLocalIndices) {
  EXPECT_EQ(nl.builds, 1);
  // partner indices are local indices
  for (size_t i = 0; i < p.size(); ++i)
    for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) ASSERT_LT(nl.partner[k], p.size());
}

// A sphere very far from the others in an open domain (what a blow-up or an
// escaping sphere produces just before its position overflows): the grid
// must coarsen, not overflow its cell count (it once did: the count along
// an open axis was an int computed from (hi - lo) / h).
TEST(NeighbourList, FarAwaySphereInOpenDomain) {
  Particles p;
  p.add(1, 0, 1e-3, 1.0, 0.0, {0, 0, 0});
  p.add(2, 0, 1e-3, 1.0, 0.0, {2.1e-3, 0, 0});
  p.add(3, 0, 1e-3, 1.0, 0.0, {1e10, -1e10, 1e10});
  NeighbourList nl;
  nl.skin = 2e-4;
  ASSERT_NO_THROW(nl.build(p, Domain{}, {}));
  ASSERT_EQ(nl.pairs(), 1u);
  EXPECT_EQ(p.id[nl.partner[0]], 2);
}

// Clusters of spheres far apart (10^2 and 10^7 of their size away, and one
// sphere at 1e10): the grid over their bounding box would have 10^20 cells;
// the sparse grid finds every pair the reference finds, and its work (the
// candidates tested) is that of the clusters alone, as if the far ones
// were not there.
TEST(NeighbourList, FarApartClustersMatchBruteForceAtTheCostOfTheClusters) {
  const double edge = box_edge({2.0, 600});
  Particles one = random_set(600, 1.0, 2.0, {0, 0, 0}, {edge, edge, edge}, 11);
  Particles p = one;
  const Vec3 offsets[2] = {{100.0 * edge, 0, 0}, {0, -1e7 * edge, 3e6 * edge}};
  for (int c = 0; c < 2; ++c)
    for (size_t k = 0; k < one.size(); ++k)
      p.add(one.id[k] + 1000000 * (c + 1), 0, one.radius[k], 1.0, 0.0, one.x[k] + offsets[c]);
  p.add(99, 0, 1.0, 1.0, 0.0, {1e10, 1e10, -1e10});
  expect_matches_reference(p, Domain{}, 0.3, 0.0);
  NeighbourList alone, spread;
  alone.skin = spread.skin = 0.3;
  alone.build(one, Domain{}, {});
  spread.build(p, Domain{}, {});
  EXPECT_EQ(spread.pairs(), 3 * alone.pairs());
  // Each copy of the cluster tests what the cluster alone does (the same
  // cells, relative to it), within the cells its bounding box cut
  // differently.
  EXPECT_LT(static_cast<double>(spread.candidates_tested),
            3.3 * static_cast<double>(alone.candidates_tested));
  EXPECT_GT(static_cast<double>(spread.candidates_tested),
            2.7 * static_cast<double>(alone.candidates_tested));
}

// A rebuild works in the buffers of the last one: the list's arrays and the
// history's keep their place when the spheres keep their number (so a
// flowing run that rebuilds every few steps does not allocate), and the
// list is the same as a fresh one's.
TEST(NeighbourList, RebuildReusesItsBuffers) {
  const double edge = box_edge({1.5, 800});
  Particles p = random_set(800, 1.0, 1.5, {0, 0, 0}, {edge, edge, edge}, 21);
  NeighbourList nl;
  nl.skin = 0.3;
  nl.build(p, Domain{}, {});
  nl.build(p, Domain{}, {});  // the first build reserved from nothing
  const uint32_t* partner = nl.partner.data();
  const uint8_t* touching = nl.touching.data();
  const Vec3* shear = nl.shear.data();
  for (size_t i = 0; i < p.size(); ++i) p.x[i] += Vec3{0.01, -0.02, 0.015} * static_cast<double>(i % 7);
  nl.build(p, Domain{}, {});
  EXPECT_EQ(nl.partner.data(), partner);
  EXPECT_EQ(nl.touching.data(), touching);
  EXPECT_EQ(nl.shear.data(), shear);
  NeighbourList fresh;
  fresh.skin = 0.3;
  fresh.build(p, Domain{}, {});
  EXPECT_EQ(nl.row_start, fresh.row_start);
  EXPECT_EQ(nl.partner, fresh.partner);
  EXPECT_EQ(nl.image, fresh.image);
}

// Per-sphere skins (adaptive_skin): a slow packing and a few spheres ten
// times faster. The fast ones get wider half skins (up to 4 skin / 2), the
// slow keep skin / 2; the list is every owned pair within r_i + r_j + h_i +
// h_j (a brute-force reference), across size classes; it holds while each
// sphere moves less than its own h_i in any direction (every pair then in
// contact is listed), and outrun() says so as soon as one passes it.
TEST(NeighbourList, PerSphereSkinsListEveryPairTheirMotionCanClose) {
  const double edge = box_edge({3.0, 900});
  Particles p = random_set(900, 1.0, 3.0, {0, 0, 0}, {edge, edge, edge}, 31);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < p.size(); ++i) {
    const double speed = i % 30 == 0 ? 10.0 : 1.0;  // one in 30 outruns the rest
    p.v[i] = speed * Vec3{u(rng), u(rng), u(rng)};
  }
  NeighbourList nl;
  nl.skin = 0.3;
  nl.adaptive_skin = true;
  nl.build(p, Domain{}, {});
  ASSERT_FALSE(nl.uniform_skin);
  int wide = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(nl.half_skin[i], 0.15);
    EXPECT_LE(nl.half_skin[i], 0.6 + 1e-15);
    wide += nl.half_skin[i] > 0.15;
  }
  EXPECT_GE(wide, 30);   // the fast ones at least
  EXPECT_LE(wide, 120);  // not the bulk (10 % of it at most, and the fast)
  std::set<IdPair> want;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < p.size(); ++j) {
      if (i == j || !owns(p.radius[i], p.id[i], p.radius[j], p.id[j])) continue;
      const double cut = p.radius[i] + p.radius[j] + nl.half_skin[i] + nl.half_skin[j];
      if (norm(p.x[i] - p.x[j]) < cut) want.emplace(p.id[i], p.id[j]);
    }
  EXPECT_TRUE(as_set(list_pairs(nl, p)) == want);
  // Each sphere moves 0.999 of its own half skin, in a random direction:
  // every touching pair is listed.
  Particles moved = p;
  for (size_t i = 0; i < p.size(); ++i) {
    Vec3 dir{u(rng), u(rng), u(rng)};
    dir *= 0.999 * nl.half_skin[i] / norm(dir);
    moved.x[i] += dir;
  }
  EXPECT_FALSE(nl.outrun(moved, 0.0));
  const std::set<IdPair> listed = as_set(list_pairs(nl, moved));
  int touching = 0;
  for (const PairRef& r : brute_force_pairs(moved, Domain{}, 0.0)) {
    EXPECT_TRUE(listed.count({r.owner_id, r.partner_id})) << r.owner_id << "-" << r.partner_id;
    ++touching;
  }
  EXPECT_GT(touching, 50);
  // One sphere a little past its own: outrun; a growth of the radii counts.
  moved.x[7] = p.x[7] + Vec3{1.001 * nl.half_skin[7], 0.0, 0.0};
  EXPECT_TRUE(nl.outrun(moved, 0.0));
  moved.x[7] = p.x[7];
  EXPECT_TRUE(nl.outrun(moved, 0.2));
}

// A run of the list through what a hopper does to it: fast spheres that
// leave the rest, spheres removed (the sink) and spheres added (a source),
// a rebuild after each; the list equals the reference every time, and the
// touching pairs keep their history through the removals and insertions.
TEST(NeighbourList, MatchesBruteForceThroughMotionRemovalAndInsertion) {
  const double edge = box_edge({1.5, 500});
  Particles p = random_set(500, 1.0, 1.5, {0, 0, 0}, {edge, edge, edge}, 5);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NeighbourList nl;
  nl.skin = 0.4;
  nl.build(p, Domain{}, {});
  int64_t next_id = 900000;
  for (int round = 0; round < 12; ++round) {
    // Every tenth sphere falls away ever faster (up to 10^4 edges); the
    // rest jitter by a fraction of the skin.
    for (size_t i = 0; i < p.size(); ++i) {
      const double fall = p.id[i] % 10 == 0 ? std::pow(10.0, round % 5) * edge : 0.0;
      p.x[i] += Vec3{0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng) - fall};
    }
    // Mark the touching pairs by id (and only those): they must come back
    // touching.
    std::set<IdPair> live;
    std::fill(nl.touching.begin(), nl.touching.end(), 0);
    for (size_t i = 0; i < p.size(); ++i)
      for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
        if (norm(p.x[i] - p.x[nl.partner[k]]) < p.radius[i] + p.radius[nl.partner[k]]) {
          nl.touching[k] = 1;
          nl.shear[k] = {1.0 * static_cast<double>(p.id[i]), 1.0 * static_cast<double>(p.id[nl.partner[k]]),
                         0.0};
          live.emplace(p.id[i], p.id[nl.partner[k]]);
        }
    // Remove one in seven (the sink), then add 20 spheres (the source).
    std::vector<uint8_t> keep(p.size(), 1);
    std::vector<uint32_t> old_of_new;
    for (size_t i = 0; i < p.size(); ++i) {
      keep[i] = (i + static_cast<size_t>(round)) % 7 != 0;
      if (keep[i]) old_of_new.push_back(static_cast<uint32_t>(i));
    }
    p.compact(keep);
    for (int k = 0; k < 20; ++k) {
      p.add(next_id++, 0, 1.2, 1.0, 0.0, {edge * (0.5 + 0.5 * u(rng)), edge * (0.5 + 0.5 * u(rng)), edge});
      old_of_new.push_back(std::numeric_limits<uint32_t>::max());
    }
    nl.build(p, Domain{}, old_of_new);
    expect_matches_reference(p, Domain{}, nl.skin, 0.0);
    std::set<IdPair> carried;
    for (size_t i = 0; i < p.size(); ++i)
      for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
        if (nl.touching[k]) {
          EXPECT_EQ(nl.shear[k].x, static_cast<double>(p.id[i]));
          EXPECT_EQ(nl.shear[k].y, static_cast<double>(p.id[nl.partner[k]]));
          carried.emplace(p.id[i], p.id[nl.partner[k]]);
        }
    for (const IdPair& c : carried) EXPECT_TRUE(live.count(c)) << c.first << " " << c.second;
    size_t should = 0;  // the live pairs whose spheres both stayed
    for (const IdPair& l : live)
      should +=
          std::count(p.id.begin(), p.id.end(), l.first) && std::count(p.id.begin(), p.id.end(), l.second);
    EXPECT_EQ(carried.size(), should) << "round " << round;
  }
}

TEST(NeighbourList, EmptyAndSingle) {
  Particles p;
  NeighbourList nl;
  nl.skin = 0.1;
  nl.build(p, Domain{}, {});
  EXPECT_EQ(nl.pairs(), 0u);
  ASSERT_EQ(nl.row_start.size(), 1u);
  p.add(1, 0, 1.0, 1.0, 0.0, {0, 0, 0});
  nl.build(p, Domain{}, {});
  EXPECT_EQ(nl.pairs(), 0u);
  EXPECT_EQ(nl.row_start.size(), 2u);
}

}  // namespace
}  // namespace demfem
