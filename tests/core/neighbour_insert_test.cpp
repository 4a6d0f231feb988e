// Checks core/src/neighbour_insert.cpp: spheres appended to a built list
// join it as a build would list them (against the O(n^2) reference, a sphere
// far outside the rest included), the old pairs keep their places' history,
// and what the insertion cannot take (a periodic axis, new spheres spread
// far apart) is left to a build.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "demfem/core/neighbour_list.hpp"

namespace demfem {
namespace {

using IdPair = std::pair<int64_t, int64_t>;

// n spheres of radii in [r, 2 r), uniform in the cube [lo, lo + edge)^3,
// ids from `first` on, in steps of 3.
void add_cloud(Particles& p, size_t n, double r, double lo, double edge, int64_t first,
               std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (size_t k = 0; k < n; ++k)
    p.add(first + 3 * static_cast<int64_t>(k), 0, r * (1.0 + u(rng)), 1.0, 0.0,
          {lo + edge * u(rng), lo + edge * u(rng), lo + edge * u(rng)});
}

bool same(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

std::set<IdPair> listed(const NeighbourList& nl, const Particles& p) {
  std::set<IdPair> out;
  for (size_t i = 0; i < p.size(); ++i)
    for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
      out.emplace(p.id[i], p.id[nl.partner[k]]);
  return out;
}

// Every owned pair with a sphere from `from` on, within r_i + r_j + h_i +
// h_j at the positions the list counts from (x_built), h its half skins.
std::set<IdPair> within_skins(const NeighbourList& nl, const Particles& p, size_t from) {
  std::set<IdPair> out;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < p.size(); ++j) {
      if (i == j || (i < from && j < from) || !owns(p.radius[i], p.id[i], p.radius[j], p.id[j])) continue;
      const double cut = p.radius[i] + p.radius[j] + nl.half_skin[i] + nl.half_skin[j];
      if (norm(nl.x_built[i] - nl.x_built[j]) < cut) out.emplace(p.id[i], p.id[j]);
    }
  return out;
}

TEST(NeighbourInsert, NewSpheresJoinAsABuildWouldListThemAndOldPairsKeepTheirHistory) {
  for (bool adaptive : {false, true}) {
    std::mt19937_64 rng(adaptive ? 3 : 4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Particles p;
    add_cloud(p, 400, 1.0, 0.0, 16.0, 1000, rng);
    p.add(5, 0, 1.5, 1.0, 0.0, {1e6, -1e6, 3e5});  // one far outside the rest
    for (size_t i = 0; i < p.size(); ++i) p.v[i] = (i % 25 == 0 ? 20.0 : 1.0) * Vec3{u(rng), u(rng), u(rng)};
    NeighbourList nl;
    nl.skin = 0.4;
    nl.adaptive_skin = adaptive;
    nl.build(p, Domain{}, {});
    ASSERT_EQ(nl.uniform_skin, !adaptive);
    // A mark on every old pair's history, by its pair of ids.
    std::vector<std::pair<IdPair, Vec3>> marks;
    for (size_t i = 0; i < p.size(); ++i)
      for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
        nl.shear[k] = {static_cast<double>(k), 1.0, 2.0};
        nl.touching[k] = k % 2;
        marks.push_back({{p.id[i], p.id[nl.partner[k]]}, nl.shear[k]});
      }
    const std::set<IdPair> old_pairs = listed(nl, p);
    // The old spheres move within their half skins; new ones arrive in the
    // cloud, over it (a source's layer) and far away, smaller and larger.
    for (size_t i = 0; i < p.size(); ++i) {
      Vec3 d{u(rng), u(rng), u(rng)};
      p.x[i] += 0.999 * nl.half_skin[i] / norm(d) * d;
    }
    const size_t old_n = p.size();
    add_cloud(p, 150, 0.8, 2.0, 12.0, 50000, rng);
    add_cloud(p, 100, 1.0, 15.0, 4.0, 60000, rng);
    p.add(70000, 0, 0.5, 1.0, 0.0, {-1.5, 8.0, 8.0});  // beside the cloud
    ASSERT_TRUE(nl.insert(p, Domain{}, old_n));
    EXPECT_EQ(nl.insertions, 1);
    EXPECT_EQ(nl.builds, 1);
    ASSERT_EQ(nl.row_start.size(), p.size() + 1);
    ASSERT_EQ(nl.half_skin.size(), p.size());
    ASSERT_EQ(nl.x_built.size(), p.size());
    for (size_t a = old_n; a < p.size(); ++a) {
      EXPECT_EQ(nl.half_skin[a], 0.2);
      EXPECT_TRUE(same(nl.x_built[a], p.x[a]));
    }
    // The old pairs as they were, the new ones exactly those a build lists.
    const std::set<IdPair> now = listed(nl, p);
    std::set<IdPair> added;
    for (const IdPair& q : now)
      if (!old_pairs.count(q)) added.insert(q);
    EXPECT_EQ(now.size(), old_pairs.size() + added.size()) << "an old pair was lost";
    size_t entries = 0;
    for (size_t i = 0; i < p.size(); ++i) entries += nl.row_start[i + 1] - nl.row_start[i];
    EXPECT_EQ(entries, now.size()) << "a pair listed twice";
    const std::set<IdPair> want = within_skins(nl, p, old_n);
    EXPECT_GT(want.size(), 200u);
    EXPECT_TRUE(added == want) << added.size() << " pairs added, " << want.size() << " within reach";
    // Every old pair's history is the one it had.
    for (const auto& [ids, mark] : marks) {
      const size_t i = static_cast<size_t>(std::find(p.id.begin(), p.id.end(), ids.first) - p.id.begin());
      bool found = false;
      for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
        if (p.id[nl.partner[k]] == ids.second) {
          found = true;
          EXPECT_TRUE(same(nl.shear[k], mark));
          EXPECT_EQ(nl.touching[k], static_cast<uint8_t>(static_cast<uint32_t>(mark.x) % 2));
          EXPECT_EQ(nl.image[k], kNoImage);
        }
      EXPECT_TRUE(found);
    }
    for (size_t i = 0; i < p.size(); ++i)
      for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
        if (!old_pairs.count({p.id[i], p.id[nl.partner[k]]})) {
          EXPECT_TRUE(same(nl.shear[k], Vec3{}));
          EXPECT_EQ(nl.touching[k], 0);
        }
    // Then every sphere moves on, the old ones to 0.999 of their half skins
    // from where the list was built, the new ones 0.999 of theirs: every
    // pair that touches is listed.
    Particles moved = p;
    for (size_t i = 0; i < p.size(); ++i) {
      Vec3 d{u(rng), u(rng), u(rng)};
      moved.x[i] = nl.x_built[i] + 0.999 * nl.half_skin[i] / norm(d) * d;
    }
    EXPECT_FALSE(nl.outrun(moved, 0.0));
    const std::set<IdPair> after = listed(nl, moved);
    int touching = 0;
    for (const PairRef& r : brute_force_pairs(moved, Domain{}, 0.0)) {
      EXPECT_TRUE(after.count({r.owner_id, r.partner_id})) << r.owner_id << "-" << r.partner_id;
      ++touching;
    }
    EXPECT_GT(touching, 100);
  }
}

TEST(NeighbourInsert, APeriodicDomainOrNewSpheresFarApartAreLeftToABuild) {
  for (bool periodic : {true, false}) {
    std::mt19937_64 rng(8);
    Particles p;
    add_cloud(p, 200, 1.0, 0.0, 16.0, 1000, rng);
    Domain d;
    d.bounded = periodic;
    d.lo = {0.0, 0.0, 0.0};
    d.hi = {16.0, 16.0, 16.0};
    d.periodic[0] = periodic;
    NeighbourList nl;
    nl.skin = 0.4;
    nl.build(p, d, {});
    const std::vector<uint32_t> rows = nl.row_start, partners = nl.partner;
    const size_t old_n = p.size();
    add_cloud(p, 20, 1.0, 0.0, 16.0, 9000, rng);
    if (!periodic) p.add(5, 0, 1.0, 1.0, 0.0, {1e6, 0.0, 0.0});  // a grid of 1e5 cells along x
    EXPECT_FALSE(nl.insert(p, d, old_n));
    EXPECT_EQ(nl.row_start, rows);
    EXPECT_EQ(nl.partner, partners);
    EXPECT_EQ(nl.half_skin.size(), old_n);
    EXPECT_EQ(nl.x_built.size(), old_n);
    EXPECT_EQ(nl.insertions, 0);
  }
}

}  // namespace
}  // namespace demfem
