// Checks *DEFINE_DE_BOND (io/src/bond_keywords.cpp): the fields land in
// Model::bonds with LS-DYNA's defaults, the set it names is resolved, the
// errors name file, line, keyword and field; and a bonded deck runs with the
// bond counts in glstat.csv and the bonds in states.h5 and states.xdmf.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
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
  const Deck d = parse_deck(join(base()), "b.k");
  ASSERT_EQ(d.model.bonds.size(), 1u);
  const BondDefinition& b = d.model.bonds[0];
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
  const Deck d = parse_deck(join(l), "b.k");
  const BondDefinition& b = d.model.bonds[0];
  EXPECT_EQ(b.nodes, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(b.sfa, 1.0);
  EXPECT_EQ(b.bendsf, 1.0);
  EXPECT_EQ(b.maxgap, 1e-4);
  EXPECT_EQ(b.pbn_s, 0.0);  // unbreakable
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
