// Checks *DEFINE_DE_BOND and *DEFINE_DE_HBOND (io/src/bond_keywords.cpp):
// the fields land in Model::bonds with their defaults, the sets they name are
// resolved (a PRECRK shell set into triangles), the errors name file, line,
// keyword and field; and a bonded deck runs with the bond counts in
// glstat.csv and the bonds in states.h5 and states.xdmf.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "support/deck_text.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

// Two touching spheres of part 2 (nodes 1, 2) bonded by part.
Lines base() {
  return {
      "*KEYWORD",                                                              // 1
      "*CONTROL_TERMINATION",                                                  // 2
      "1e-4",                                                                  // 3
      "*MAT_ELASTIC",                                                          // 4
      "1,2500,1e8,0.25",                                                       // 5
      "*PART",                                                                 // 6
      "rock",                                                                  // 7
      "2,0,1",                                                                 // 8
      "*NODE",                                                                 // 9
      "1,0,0,0",                                                               // 10
      "2,0.002,0,0",                                                           // 11
      "*ELEMENT_DISCRETE_SPHERE",                                              // 12
      "1,2,0,0,0.001",                                                         // 13
      "2,2,0,0,0.001",                                                         // 14
      "*SET_NODE_LIST",                                                        // 15
      "7",                                                                     // 16
      "1,2",                                                                   // 17
      "*DEFINE_DE_BOND",                                                       // 18
      fixed_card10({"2", "3"}),                                                // 19
      fixed_card10({"1e8", "0.5", "2e6", "3e6", "0.8", "0.1", "-1", "0.01"}),  // 20
  };
}

TEST(DeckBond, FieldsLandInTheModel) {
  const world::WorldModel d = parse_deck(join(base()), "b.k");
  ASSERT_EQ(d.dem.bonds.size(), 1u);
  const BondDefinition& b = d.dem.bonds[0];
  EXPECT_EQ(b.parts, std::vector<int32_t>{0});
  EXPECT_EQ(b.pbn, 1e8);
  EXPECT_EQ(b.pbs, 0.5);
  EXPECT_EQ(b.pbn_s, 2e6);
  EXPECT_EQ(b.pbs_s, 3e6);
  EXPECT_EQ(b.sfa, 0.8);
  EXPECT_EQ(b.alpha, 0.1);
  EXPECT_EQ(b.bendsf, 0.0);  // -1: bending and twisting left out of the stresses
  EXPECT_EQ(b.maxgap, 0.01);
}

TEST(DeckBond, DefaultsAndNodeSets) {
  Lines l = base();
  l[18] = fixed_card10({"7", "0"});
  l[19] = fixed_card10({"1e8", "0.5"});
  const world::WorldModel d = parse_deck(join(l), "b.k");
  const BondDefinition& b = d.dem.bonds[0];
  EXPECT_EQ(b.nodes, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(b.sfa, 1.0);
  EXPECT_EQ(b.bendsf, 1.0);
  EXPECT_EQ(b.maxgap, 1e-4);
  EXPECT_EQ(b.pbn_s, 0.0);  // unbreakable
}

TEST(DeckBond, Parallel) {
  Lines l = base();
  EXPECT_FALSE(parse_deck(join(l), "b.k").dem.bonds[0].parallel);  // blank: no contact
  l[18] = fixed_card10({"2", "3", "", "", "", "", "1"});           // PARALLEL, columns 61-70
  EXPECT_TRUE(parse_deck(join(l), "b.k").dem.bonds[0].parallel);
  l[18] = fixed_card10({"2", "3", "", "", "", "", "0"});
  EXPECT_FALSE(parse_deck(join(l), "b.k").dem.bonds[0].parallel);
  l[18] = fixed_card10({"2", "3", "", "", "", "", "2"});
  EXPECT_TRUE(contains(error_of(l), "bad.k:19: *DEFINE_DE_BOND: field PARALLEL = 2")) << error_of(l);
  l[18] = "2,3,1,0,,,1";  // free format
  EXPECT_TRUE(parse_deck(join(l), "b.k").dem.bonds[0].parallel);
}

// The same spheres bonded by *DEFINE_DE_HBOND (lines 18-20): card 1 SID,
// STYPE, IDIM, PRECRK, PACK, THICK, PARALLEL; card 2 PBK_SF, PBS_SF, FRGK,
// FRGS, BONDR, ALPHA.
Lines hbond(const std::vector<std::string>& card1, const std::vector<std::string>& card2) {
  Lines l = base();
  l[17] = "*DEFINE_DE_HBOND";
  l[18] = fixed_card10(card1);
  l[19] = fixed_card10(card2);
  return l;
}

// A rigid shell part 4 held in every dof (*MAT_RIGID CMO 1, CON1 7, CON2 7)
// in the plane x = 0.001 between the spheres: quad 21 (nodes 11-14, the
// centre line of the spheres crosses it inside triangle (11, 13, 14)) and
// triangle 22 (nodes 11, 12, 14), both in shell set 5 (lines 21-40).
Lines with_crack_shells(Lines l) {
  const Lines more = {
      "*SECTION_SHELL",        // 21
      "1,2",                   // 22
      "0.001",                 // 23
      "*MAT_RIGID",            // 24
      "3,7800,2e11,0.3",       // 25
      "1,7,7",                 // 26
      "*PART",                 // 27
      "crack",                 // 28
      "4,1,3",                 // 29
      "*NODE",                 // 30
      "11,0.001,-0.01,-0.01",  // 31
      "12,0.001,0.012,-0.01",  // 32
      "13,0.001,0.012,0.01",   // 33
      "14,0.001,-0.01,0.01",   // 34
      "*ELEMENT_SHELL",        // 35
      "21,4,11,12,13,14",      // 36
      "22,4,11,12,14",         // 37: N4 blank, a triangle
      "*SET_SHELL_LIST",       // 38
      "5",                     // 39
      "21,22",                 // 40
  };
  l.insert(l.end(), more.begin(), more.end());
  return l;
}

TEST(DeckHbond, Defaults) {
  Lines l = hbond({"2", "3"}, {});
  l.pop_back();  // card 2 may be left out: all its fields have defaults
  const world::WorldModel d = parse_deck(join(l), "b.k");
  ASSERT_EQ(d.dem.bonds.size(), 1u);
  const BondDefinition& b = d.dem.bonds[0];
  EXPECT_EQ(b.law, BondDefinition::Law::Moduli);
  EXPECT_EQ(b.parts, std::vector<int32_t>{0});
  EXPECT_EQ(b.dim, 3);
  EXPECT_EQ(b.thick, 0.0);
  EXPECT_EQ(b.pack, 0.0);  // measured
  EXPECT_FALSE(b.parallel);
  EXPECT_TRUE(b.precrack.empty());
  EXPECT_EQ(b.pbk_sf, 1.0);
  EXPECT_EQ(b.pbs_sf, 1.0);
  EXPECT_EQ(b.frgk, 0.0);  // unbreakable
  EXPECT_EQ(b.frgs, 0.0);
  EXPECT_EQ(b.bondr, 1.05);
  EXPECT_EQ(b.alpha, 0.0);
  // Zeros take the defaults too.
  const world::WorldModel dz =
      parse_deck(join(hbond({"2", "3", "0", "0", "0", "0", "0"}, {"0", "0", "0", "0", "0", "0"})), "b.k");
  const BondDefinition& z = dz.dem.bonds[0];
  EXPECT_EQ(z.dim, 3);
  EXPECT_EQ(z.pbk_sf, 1.0);
  EXPECT_EQ(z.pbs_sf, 1.0);
  EXPECT_EQ(z.bondr, 1.05);
}

TEST(DeckHbond, GivenValues) {
  Lines l = hbond({"7", "0", "3", "0", "0.6", "", "1"}, {"0.8", "1.2", "30", "45", "1.2", "0.05"});
  const world::WorldModel db = parse_deck(join(l), "b.k");
  const BondDefinition& b = db.dem.bonds[0];
  EXPECT_EQ(b.law, BondDefinition::Law::Moduli);
  EXPECT_EQ(b.nodes, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(b.dim, 3);
  EXPECT_EQ(b.pack, 0.6);
  EXPECT_TRUE(b.parallel);
  EXPECT_EQ(b.pbk_sf, 0.8);
  EXPECT_EQ(b.pbs_sf, 1.2);
  EXPECT_EQ(b.frgk, 30.0);
  EXPECT_EQ(b.frgs, 45.0);
  EXPECT_EQ(b.bondr, 1.2);
  EXPECT_EQ(b.alpha, 0.05);
  // IDIM 2: a plate of thickness THICK; the _TITLE variant.
  l = hbond({"2", "3", "2", "", "0.9", "0.004"}, {"", "", "12"});
  l[17] = "*DEFINE_DE_HBOND_TITLE";
  l.insert(l.begin() + 18, "plate bonds");
  const world::WorldModel dp = parse_deck(join(l), "b.k");
  const BondDefinition& p = dp.dem.bonds[0];
  EXPECT_EQ(p.dim, 2);
  EXPECT_EQ(p.thick, 0.004);
  EXPECT_EQ(p.pack, 0.9);
  EXPECT_EQ(p.frgk, 12.0);
  EXPECT_FALSE(p.parallel);
}

TEST(DeckHbond, BothKeywordsInDeckOrder) {
  Lines l = hbond({"2", "3"}, {"", "", "5"});
  const Lines bond = {"*DEFINE_DE_BOND", fixed_card10({"7", "0", "", "", "", "", "1"}),
                      fixed_card10({"1e8", "0.5"})};
  l.insert(l.end(), bond.begin(), bond.end());
  const world::WorldModel d = parse_deck(join(l), "b.k");
  ASSERT_EQ(d.dem.bonds.size(), 2u);
  EXPECT_EQ(d.dem.bonds[0].law, BondDefinition::Law::Moduli);
  EXPECT_EQ(d.dem.bonds[0].frgk, 5.0);
  EXPECT_FALSE(d.dem.bonds[0].parallel);
  EXPECT_EQ(d.dem.bonds[1].law, BondDefinition::Law::Parallel);
  EXPECT_EQ(d.dem.bonds[1].pbn, 1e8);
  EXPECT_TRUE(d.dem.bonds[1].parallel);
}

TEST(DeckHbond, PrecrackTriangles) {
  const world::WorldModel d = parse_deck(join(with_crack_shells(hbond({"2", "3", "", "5"}, {}))), "b.k");
  const std::vector<std::array<Vec3, 3>>& t = d.dem.bonds.at(0).precrack;
  ASSERT_EQ(t.size(), 3u);  // quad 21: two; triangle 22: one
  const Vec3 x11{0.001, -0.01, -0.01}, x12{0.001, 0.012, -0.01}, x13{0.001, 0.012, 0.01},
      x14{0.001, -0.01, 0.01};
  auto same = [](const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
    for (size_t k = 0; k < 3; ++k)
      if (a[k].x != b[k].x || a[k].y != b[k].y || a[k].z != b[k].z) return false;
    return true;
  };
  EXPECT_TRUE(same(t[0], {x11, x12, x13}));  // (n1, n2, n3)
  EXPECT_TRUE(same(t[1], {x11, x13, x14}));  // (n1, n3, n4)
  EXPECT_TRUE(same(t[2], {x11, x12, x14}));
  // The shells stay an FE part of the deck.
  EXPECT_EQ(d.fem.blocks.size(), 1u);
  EXPECT_EQ(d.fem.blocks[0].size(), 2u);
  // *SET_SHELL is read as *SET_SHELL_LIST.
  Lines l = with_crack_shells(hbond({"2", "3", "", "5"}, {}));
  l[37] = "*SET_SHELL";
  EXPECT_EQ(parse_deck(join(l), "b.k").dem.bonds.at(0).precrack.size(), 3u);
}

TEST(DeckHbond, ErrorsNameTheLineAndField) {
  auto error_for = [](const std::vector<std::string>& c1, const std::vector<std::string>& c2) {
    return error_of(with_crack_shells(hbond(c1, c2)));
  };
  const std::string card1 = "bad.k:19: *DEFINE_DE_HBOND: ";
  const std::string card2 = "bad.k:20: *DEFINE_DE_HBOND: ";
  std::string msg = error_for({"2", "3", "1"}, {});
  EXPECT_TRUE(contains(msg, card1 + "field IDIM = 1 is not supported")) << msg;
  msg = error_for({"2", "3", "2"}, {});
  EXPECT_TRUE(contains(msg, card1 + "field THICK")) << msg;
  EXPECT_TRUE(contains(msg, "IDIM = 2")) << msg;
  msg = error_for({"2", "3", "3", "", "", "0.01"}, {});
  EXPECT_TRUE(contains(msg, card1 + "field THICK must be blank or 0 with IDIM = 3")) << msg;
  msg = error_for({"2", "3", "", "", "", "0.01"}, {});  // IDIM blank: 3
  EXPECT_TRUE(contains(msg, card1 + "field THICK")) << msg;
  msg = error_for({"2", "3", "", "", "1"}, {});
  EXPECT_TRUE(contains(msg, card1 + "field PACK must lie in (0, 1)")) << msg;
  msg = error_for({"2", "3", "", "", "-0.5"}, {});
  EXPECT_TRUE(contains(msg, card1 + "field PACK")) << msg;
  msg = error_for({"2", "3", "", "", "", "", "3"}, {});
  EXPECT_TRUE(contains(msg, card1 + "field PARALLEL = 3")) << msg;
  msg = error_for({"2", "4"}, {});
  EXPECT_TRUE(contains(msg, card1 + "field STYPE = 4")) << msg;
  msg = error_for({"2", "3"}, {"", "", "-1"});
  EXPECT_TRUE(contains(msg, card2 + "field FRGK")) << msg;
  EXPECT_TRUE(contains(msg, "must not be negative")) << msg;
  msg = error_for({"2", "3"}, {"", "", "", "-1"});
  EXPECT_TRUE(contains(msg, card2 + "field FRGS")) << msg;
  msg = error_for({"2", "3"}, {"", "", "", "", "0.9"});
  EXPECT_TRUE(contains(msg, card2 + "field BONDR")) << msg;
  EXPECT_TRUE(contains(msg, "at least 1")) << msg;
  msg = error_for({"2", "3"}, {"-1"});
  EXPECT_TRUE(contains(msg, card2 + "field PBK_SF")) << msg;
  msg = error_for({"2", "3"}, {"", "-2"});
  EXPECT_TRUE(contains(msg, card2 + "field PBS_SF")) << msg;
  msg = error_for({"2", "3"}, {"", "", "", "", "", "1.5"});
  EXPECT_TRUE(contains(msg, card2 + "field ALPHA")) << msg;
  msg = error_for({"2", "3", "", "9"}, {});
  EXPECT_TRUE(contains(msg, card1 + "field PRECRK: shell set 9 is not defined")) << msg;
  Lines l = with_crack_shells(hbond({"2", "3", "", "5"}, {}));
  l[39] = "21,23";
  msg = error_of(l);
  EXPECT_TRUE(contains(msg, card1 + "field PRECRK: shell 23 of shell set 5 is not defined")) << msg;
  l = hbond({"2", "3"}, {});
  l.push_back("1,1,1");
  msg = error_of(l);
  EXPECT_TRUE(contains(msg, "bad.k:21: *DEFINE_DE_HBOND: unexpected extra card")) << msg;
}

TEST(DeckBond, ErrorsNameTheLineAndField) {
  Lines l = base();
  l[18] = fixed_card10({"2", "1"});
  EXPECT_TRUE(contains(error_of(l), "bad.k:19: *DEFINE_DE_BOND: field STYPE = 1")) << error_of(l);
  l = base();
  l[18] = fixed_card10({"2", "3", "3"});
  EXPECT_TRUE(contains(error_of(l), "field BDFORM")) << error_of(l);
  l = base();
  l[19] = fixed_card10({"0", "0.5"});
  EXPECT_TRUE(contains(error_of(l), "bad.k:20: *DEFINE_DE_BOND: field PBN")) << error_of(l);
  l = base();
  l[19] = fixed_card10({"1e8", "0.5", "0", "0", "1", "2"});
  EXPECT_TRUE(contains(error_of(l), "field ALPHA")) << error_of(l);
  l = base();
  l[18] = fixed_card10({"9", "3"});
  EXPECT_TRUE(contains(error_of(l), "part 9 is not a sphere part")) << error_of(l);
  l = base();
  l[18] = fixed_card10({"9", "0"});
  EXPECT_TRUE(contains(error_of(l), "node set 9 is not defined")) << error_of(l);
}

using DeckBondRun = TempDir;

// The last value of a glstat.csv column.
std::string last_glstat(const std::filesystem::path& dir, const std::string& column) {
  const std::vector<std::string> rows = split(slurp(dir / "glstat.csv"), '\n');
  const std::vector<std::string> head = split(rows.front(), ','), last = split(rows.back(), ',');
  const size_t k = static_cast<size_t>(std::find(head.begin(), head.end(), column) - head.begin());
  EXPECT_LT(k, head.size()) << column;
  return k < head.size() ? last.at(k) : std::string();
}

// The pre-crack's shells are an ordinary rigid FE part held in every dof;
// the deck runs, and the crack keeps the one pair from bonding.
TEST_F(DeckBondRun, APrecrackOnAHeldRigidPartRuns) {
  RunOptions opt;
  opt.out_dir = dir.string();
  const world::WorldModel deck = parse_deck(join(with_crack_shells(hbond({"2", "3", "", "5"}, {}))), "b.k");
  ASSERT_EQ(deck.dem.bonds.at(0).precrack.size(), 3u);
  const Summary s = run_case(deck, opt);
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(last_glstat(dir, "bonds"), "0");
  EXPECT_EQ(last_glstat(dir, "broken_bonds"), "0");
  // Without PRECRK the pair bonds.
  const std::filesystem::path whole = dir / "whole";
  std::filesystem::create_directories(whole);
  opt.out_dir = whole.string();
  const Summary w = run_case(parse_deck(join(with_crack_shells(hbond({"2", "3"}, {}))), "b.k"), opt);
  ASSERT_EQ(w.status, "ok") << w.message;
  EXPECT_EQ(last_glstat(whole, "bonds"), "1");
}

TEST_F(DeckBondRun, ARunCountsTheBondsInGlstat) {
  RunOptions opt;
  opt.out_dir = dir.string();
  const Summary s = run_case(parse_deck(join(base()), "b.k"), opt);
  ASSERT_EQ(s.status, "ok") << s.message;
  const std::vector<std::string> rows = split(slurp(dir / "glstat.csv"), '\n');
  const std::vector<std::string> head = split(rows.front(), ','), last = split(rows.back(), ',');
  const size_t bonds = static_cast<size_t>(std::find(head.begin(), head.end(), "bonds") - head.begin());
  const size_t broken =
      static_cast<size_t>(std::find(head.begin(), head.end(), "broken_bonds") - head.begin());
  ASSERT_LT(bonds, head.size());
  ASSERT_LT(broken, head.size());
  EXPECT_EQ(last.at(bonds), "1");
  EXPECT_EQ(last.at(broken), "0");
  EXPECT_EQ(s.contacts, 0);  // the bonded pair has no contact
  // The bond in states.h5, drawn as a line between the spheres' rows.
  const hid_t file = H5Fopen((dir / "states.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const Dataset topo = shape(file, "states/000000/bonds/topology");
  EXPECT_EQ(topo.rank, 2);
  EXPECT_EQ(topo.dims[0], 1u);
  EXPECT_EQ(topo.dims[1], 2u);
  const std::vector<int64_t> rows_ab =
      read_all<int64_t>(file, "states/000000/bonds/topology", H5T_NATIVE_INT64, 2);
  const std::vector<int64_t> ids = read_all<int64_t>(file, "states/000000/id", H5T_NATIVE_INT64, 2);
  const std::vector<int64_t> pair =
      read_all<int64_t>(file, "states/000000/bonds/spheres", H5T_NATIVE_INT64, 2);
  EXPECT_EQ(ids.at(static_cast<size_t>(rows_ab.at(0))), pair.at(0));
  EXPECT_EQ(ids.at(static_cast<size_t>(rows_ab.at(1))), pair.at(1));
  H5Fclose(file);
  const std::string xdmf = slurp(dir / "states.xdmf");
  EXPECT_TRUE(contains(xdmf, "TopologyType=\"Polyline\"")) << xdmf;
  EXPECT_TRUE(contains(xdmf, "bonds/sigma"));
}

}  // namespace
}  // namespace demfem::io
