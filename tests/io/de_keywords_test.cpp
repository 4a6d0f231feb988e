// Checks io/src/de_keywords.cpp for *DEMFEM_DE_PAIR: the fields land in
// Model::pairs (a blank field keeps the global value), the coefficients a
// pair's contact model gets, and the errors name file, line, keyword and field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "demfem/core/forces.hpp"
#include "demfem/io/deck.hpp"
#include "support/deck_text.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

// Sphere parts 1, 2 and 3, a shell part 9; the global FRIC 0.3, NDAMP 0.2.
Lines base() {
  return {
      "*KEYWORD",                      // 1
      "*CONTROL_TERMINATION",          // 2
      "0.1",                           // 3
      "*CONTROL_DISCRETE_ELEMENT",     // 4
      "0.2,0.1,0.3,0.01,0.01,0.2857",  // 5
      "*DEMFEM_DE_MODEL",              // 6
      "0,0.7,0.05",                    // 7
      "*MAT_ELASTIC",                  // 8
      "1,2500,1e7,0.3",                // 9
      "*PART",                         // 10
      "a",                             // 11
      "1,0,1",                         // 12
      "*PART",                         // 13
      "b",                             // 14
      "2,0,1",                         // 15
      "*PART",                         // 16
      "c",                             // 17
      "3,0,1",                         // 18
      "*SECTION_SHELL",                // 19
      "5,2",                           // 20
      "0.001",                         // 21
      "*MAT_RIGID",                    // 22
      "2,7850,2e11,0.3",               // 23
      "*PART",                         // 24
      "plate",                         // 25
      "9,5,2",                         // 26
      "*NODE",                         // 27
      "1,0,0,0",                       // 28
      "2,1,0,0",                       // 29
      "3,1,1,0",                       // 30
      "4,0,1,0",                       // 31
      "*ELEMENT_SHELL",                // 32
      "1,9,1,2,3,4",                   // 33
  };
}

Lines with_pairs(const Lines& cards) {
  Lines l = base();
  l.push_back("*DEMFEM_DE_PAIR");  // 34
  l.insert(l.end(), cards.begin(), cards.end());
  return l;
}

TEST(DeckDePair, FieldsLandInTheModelAndBlanksKeepTheGlobalValues) {
  const world::WorldModel d = parse_deck(
      join(with_pairs({fixed_card10({"1", "2", "0.6", "", "0.1", "0.9", "0.5", ""}), "3,3,,0.02"})),
      "pairs.k");
  ASSERT_EQ(d.dem.pairs.size(), 2u);
  const DePair& p = d.dem.pairs[0];
  EXPECT_EQ(p.part_i, 0);
  EXPECT_EQ(p.part_j, 1);
  EXPECT_EQ(p.fric, 0.6);
  EXPECT_FALSE(p.fricr);
  EXPECT_EQ(p.frict, 0.1);
  EXPECT_EQ(p.cor, 0.9);
  EXPECT_EQ(p.ndamp, 0.5);
  EXPECT_FALSE(p.tdamp);
  const DePair& q = d.dem.pairs[1];
  EXPECT_EQ(q.part_i, 2);
  EXPECT_EQ(q.part_j, 2);
  EXPECT_FALSE(q.fric);
  EXPECT_EQ(q.fricr, 0.02);
  // Resolved: the pair's own where given, the global values elsewhere, either way round.
  const PairCoefficients c = d.dem.pair_coefficients(1, 0);
  EXPECT_EQ(c.fric, 0.6);
  EXPECT_EQ(c.fricr, 0.01);
  EXPECT_EQ(c.frict, 0.1);
  EXPECT_EQ(c.ndamp, 0.5);
  EXPECT_EQ(c.tdamp, 0.1);
  EXPECT_EQ(c.beta, law::hertz_beta(0.9));
  const PairCoefficients g = d.dem.pair_coefficients(0, 2);  // no pair: the global ones
  EXPECT_EQ(g.fric, 0.3);
  EXPECT_EQ(g.ndamp, 0.2);
  EXPECT_EQ(g.frict, 0.05);
  EXPECT_EQ(g.beta, law::hertz_beta(0.7));
  // And the contact models of the run follow them.
  const ContactParameters cp = ContactParameters::from(d.dem);
  EXPECT_EQ(cp.pair_model(0, 1).mu, 0.6);
  EXPECT_EQ(cp.pair_model(1, 0).mu, 0.6);
  EXPECT_EQ(cp.pair_model(0, 0).mu, 0.3);
  EXPECT_EQ(cp.pair_model(2, 2).mu_r, 0.02);
  EXPECT_EQ(cp.pair_model(0, 1).linear.ndamp, 0.5);
  EXPECT_TRUE(cp.options.rolling && cp.options.twisting && cp.options.tangential);
}

TEST(DeckDePair, ASubModelThatOnePairTurnsOnRunsForEveryPair) {
  // FRICR 0 globally, rolling for one pair only: the kernel runs the rolling
  // spring (the other pairs get zero torque from it).
  Lines l = base();
  l[4] = "0.2,0.1,0.3,0.0,0.01,0.2857";
  l.push_back("*DEMFEM_DE_PAIR");
  l.push_back("1,1,,0.05");
  const ContactParameters cp = ContactParameters::from(parse_deck(join(l), "pairs.k").dem);
  EXPECT_TRUE(cp.options.rolling);
  EXPECT_EQ(cp.pair_model(0, 0).mu_r, 0.05);
  EXPECT_EQ(cp.pair_model(0, 1).mu_r, 0.0);
}

TEST(DeckDePairErrors, NameFileLineKeywordAndField) {
  const std::string at = "bad.k:35: *DEMFEM_DE_PAIR: ";
  std::string msg = error_of(with_pairs({"1,2,0.4", "2,1,0.5"}));
  EXPECT_TRUE(
      contains(msg, "bad.k:36: *DEMFEM_DE_PAIR: the pair of parts 2 and 1 is named twice (also on line 35)"))
      << msg;
  msg = error_of(with_pairs({"1,7,0.4"}));
  EXPECT_TRUE(contains(msg, "bad.k:35: *DEMFEM_DE_PAIR: field PIDJ: part 7 is not defined (*PART)")) << msg;
  msg = error_of(with_pairs({"9,1,0.4"}));
  EXPECT_TRUE(contains(msg, at + "field PIDI: part 9 is a shell part")) << msg;
  msg = error_of(with_pairs({"1,2,-0.1"}));
  EXPECT_TRUE(contains(msg, at + "field FRIC must not be negative")) << msg;
  msg = error_of(with_pairs({"1,2,,,,1.5"}));
  EXPECT_TRUE(contains(msg, at + "field COR must lie in (0, 1]")) << msg;
  msg = error_of(with_pairs({"1,2,,,,,1.2"}));
  EXPECT_TRUE(contains(msg, at + "field NDAMP must lie in [0, 1]")) << msg;
  msg = error_of(with_pairs({"1,2,,,,,,nan"}));
  EXPECT_TRUE(contains(msg, at + "field TDAMP")) << msg;
  msg = error_of(with_pairs({"0,2,0.4"}));
  EXPECT_TRUE(contains(msg, at + "field PIDI must be a positive part id")) << msg;
  msg = error_of(with_pairs({"1,2,abc"}));
  EXPECT_TRUE(contains(msg, "bad.k:35")) << msg;
  EXPECT_TRUE(contains(msg, "FRIC")) << msg;
  // The rule on the global card names its own line.
  Lines l = base();
  l[4] = "1.5,0.1,0.3";
  msg = error_of(l);
  EXPECT_TRUE(contains(msg, "bad.k:5: *CONTROL_DISCRETE_ELEMENT: field NDAMP must lie in [0, 1]")) << msg;
}

}  // namespace
}  // namespace demfem::io
