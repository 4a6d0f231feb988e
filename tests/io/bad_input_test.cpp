// The minimal decks of issue 12 ("bad input and silent misreads"), each a
// regression test through parse_deck and run_case: the output schedule that
// never advanced, runs that would end before their first step or need more
// than 1e10 steps, ENDCYC and DTMIN, energies that overflow, spheres placed
// on one centre or inside a wall, and values strtod took but a deck never
// means. Every case ends with a clear error (or a warning) and never "ok"
// with garbage.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "support/io_support.hpp"
#include "support/thrown.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

// Two spheres resting apart on a floor, 100 steps of 1e-5 s.
std::string deck(const std::string& termination = "1.0e-3", const std::string& timestep = "1.0e-5",
                 const std::string& glstat = "2.0e-4", const std::string& material = "1,2500.0,1.0e7,0.3",
                 const std::string& nodes = "1,0.0,0.0,1.0e-3\n2,5.0e-3,0.0,1.0e-3",
                 const std::string& extra = "") {
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + termination + "\n*CONTROL_TIMESTEP\n" + timestep +
         "\n*DATABASE_GLSTAT\n" + glstat + "\n*MAT_ELASTIC\n" + material + "\n*PART\ngrains\n1,0,1\n*NODE\n" +
         nodes +
         "\n*ELEMENT_DISCRETE_SPHERE\n1,1,0,0,1.0e-3\n2,1,0,0,1.0e-3\n*RIGIDWALL_PLANAR\n0\n0,0,0,0,0,1\n"
         "*LOAD_BODY_Z\n0,9.81\n" +
         extra + "*END\n";
}

// Reading the deck refuses it; the message.
std::string deck_error(const std::string& text) {
  return thrown_message([&] { parse_deck(text, "bad.k"); });
}

using BadInput = TempDir;

Summary run(const std::string& text, const fs::path& dir, std::FILE* log = nullptr) {
  return run_case(parse_deck(text, "bad.k"), {dir.string(), 0.0, log});
}

// The same, with what the run said (its warnings) in `said`.
Summary run_logged(const std::string& text, const fs::path& dir, std::string& said) {
  std::FILE* log = std::tmpfile();
  const Summary s = run(text, dir, log);
  std::rewind(log);
  char buf[4096] = {};
  said.assign(buf, std::fread(buf, 1, sizeof buf - 1, log));
  std::fclose(log);
  return s;
}

// next += interval never moved once next + interval == next: the run hung.
TEST_F(BadInput, OutputIntervalBelowTheRoundingOfTimeEndsAndWritesEveryStep) {
  const auto t0 = std::chrono::steady_clock::now();
  const Summary s = run(deck("1.0e-3", "1.0e-5", "1.0e-30"), dir);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.steps, 100);
  // a row at the start and after each of the 100 steps
  EXPECT_EQ(split(slurp(dir / "glstat.csv"), '\n').size(), 1u + 101u);
}

TEST_F(BadInput, StepLongerThanTheEndTimeIsRefused) {
  // DTINIT 1e20 (the schedule hung on it too), and a modulus so small that
  // the stable step (1.6e45 s) exceeds ENDTIM: "0 steps, ok" before.
  for (const std::string& text :
       {deck("1.0e-3", "1.0e20"), deck("1.0e-3", "0.0", "2.0e-4", "1,2500.0,1.0e-90,0.3")}) {
    const Summary s = run(text, dir);
    EXPECT_EQ(s.status, "error");
    EXPECT_TRUE(contains(s.message, "is longer than ENDTIM 0.001")) << s.message;
  }
}

TEST_F(BadInput, RunOfMoreThan1e10StepsIsRefused) {
  for (const std::string& text : {deck("1.0e-3", "0.0", "2.0e-4", "1,2500.0,1.0e103,0.3"),  // E
                                  deck("1.0e-3", "0.0", "2.0e-4", "1,1.0e-103,1.0e7,0.3"),  // RO
                                  deck("1.0e-3", "1.0e-160"),                               // DTINIT
                                  deck("9.0e18", "1.0e-5", "0.0")}) {                       // ENDTIM
    const Summary s = run(text, dir);
    EXPECT_EQ(s.status, "error");
    EXPECT_TRUE(contains(s.message, "steps, more than 1e+10")) << s.message;
  }
}

TEST_F(BadInput, EndTimeThatUnderflowsIsRefusedWhereItIsRead) {
  EXPECT_TRUE(
      contains(deck_error(deck("1.0e-320")), "field ENDTIM = '1.0e-320' is not a number within the range"));
  EXPECT_TRUE(contains(deck_error(deck("1.0e400")), "field ENDTIM"));
}

TEST_F(BadInput, EndCycleStopsTheRunThere) {
  const Summary s = run(deck("1.0e-3,37"), dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.steps, 37);
  EXPECT_TRUE(contains(deck_error(deck("1.0e-3,-5")), "ENDCYC must not be negative"));
}

TEST_F(BadInput, DtminOfOneOrMoreIsRefusedAndBelowOneNeverStopsAFixedStep) {
  EXPECT_TRUE(contains(deck_error(deck("1.0e-3,0,1.0")), "DTMIN must lie in [0, 1)"));
  const Summary s = run(deck("1.0e-3,0,0.5"), dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.steps, 100);
}

TEST_F(BadInput, IgnoredTerminationFieldsAreNamedInAWarning) {
  const world::WorldModel m = parse_deck(deck("1.0e-3,0,0.0,0.1"), "bad.k");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_TRUE(contains(m.warnings[0], "bad.k:3: *CONTROL_TERMINATION: field ENDENG is ignored"))
      << m.warnings[0];
}

TEST_F(BadInput, VelocityWhoseEnergyOverflowsIsRefused) {
  const std::string text = deck() + "";
  const std::string with_v =
      text.substr(0, text.find("*END")) + "*INITIAL_VELOCITY_NODE\n1,1.0e200,0,0\n*END\n";
  const Summary s = run(with_v, dir);
  EXPECT_EQ(s.status, "error");
  EXPECT_TRUE(contains(s.message, "node 1: its kinetic energy overflows")) << s.message;
}

TEST_F(BadInput, LoadCurveThatOverflowsTheEnergyStopsTheRunNonZero) {
  std::string text = deck();
  text.replace(text.find("*LOAD_BODY_Z\n0,9.81"), 19,
               "*LOAD_BODY_Z\n7,1.0\n*DEFINE_CURVE\n7\n0.0,1.0e300\n1.0,1.0e300");
  const Summary s = run(text, dir);
  EXPECT_EQ(s.status, "error");
  EXPECT_EQ(s.code, Status::NonFiniteState);
  EXPECT_TRUE(contains(s.message, "finite")) << s.message;
}

// A blank coordinate puts two spheres on one centre: the run ended "ok"
// with -nan energies.
TEST_F(BadInput, SpheresOnOneCentreAreRefused) {
  const Summary s =
      run(deck("1.0e-3", "1.0e-5", "2.0e-4", "1,2500.0,1.0e7,0.3", "1,0.0,0.0,1.0e-3\n2,,0.0,1.0e-3"), dir);
  EXPECT_EQ(s.status, "error");
  EXPECT_TRUE(contains(s.message, "nodes 1 and 2 overlap by 0.002 (200 % of the smaller radius)"))
      << s.message;
}

TEST_F(BadInput, InitialPenetrationsAreAWarningOrWithPenchkARefusal) {
  const std::string nodes = "1,0.0,0.0,1.0e-3\n2,1.5e-3,0.0,1.0e-3";  // 50 % of the radius
  std::string text;
  const Summary s = run_logged(deck("1.0e-3", "1.0e-5", "2.0e-4", "1,2500.0,1.0e7,0.3", nodes), dir, text);
  EXPECT_EQ(s.status, "ok") << s.message;
  EXPECT_TRUE(contains(text, "demfem: warning: 1 initial overlap deeper than PENTOL = 1 %")) << text;
  EXPECT_TRUE(contains(text, "nodes 1 and 2 overlap by 0.0005 (50 %")) << text;
  const Summary r = run(deck("1.0e-3", "1.0e-5", "2.0e-4", "1,2500.0,1.0e7,0.3", nodes,
                             "*DEMFEM_DE_MODEL\n0,1.0,0.0,0.0,0.0,1\n"),
                        dir);
  EXPECT_EQ(r.status, "error");
  EXPECT_TRUE(contains(r.message, "PENCHK = 1")) << r.message;
  // a sphere 99 % through a planar wall
  const Summary w =
      run(deck("1.0e-3", "1.0e-5", "2.0e-4", "1,2500.0,1.0e7,0.3", "1,0.0,0.0,1.0e-5\n2,5.0e-3,0.0,1.0e-3",
               "*DEMFEM_DE_MODEL\n0,1.0,0.0,0.0,0.0,1\n"),
          dir);
  EXPECT_TRUE(contains(w.message, "node 1 overlaps *RIGIDWALL_PLANAR 1 by 0.00099 (99 % of its radius)"))
      << w.message;
}

TEST_F(BadInput, HexadecimalIsNotANumber) {
  // 0x10 was read as 16
  EXPECT_TRUE(contains(deck_error(deck("1.0e-3", "1.0e-5", "2.0e-4", "0x10,2500.0,1.0e7,0.3")),
                       "field MID = '0x10'"));
  EXPECT_TRUE(
      contains(deck_error(deck("1.0e-3", "1.0e-5", "2.0e-4", "1,0x10,1.0e7,0.3")), "field RO = '0x10'"));
}

// ENDTIM 1.600000000e-03 in fixed columns was read as 1.6: a run 1000 times longer.
TEST_F(BadInput, ValueWiderThanItsColumnIsRefusedWithTheHintToUseCommas) {
  const std::string msg = deck_error(deck("1.600000000e-03"));
  EXPECT_TRUE(
      contains(msg, "bad.k:3: *CONTROL_TERMINATION: field ENDTIM (columns 1-10) runs on into column 11"))
      << msg;
  EXPECT_TRUE(contains(msg, "commas")) << msg;
  // its comma form is read
  EXPECT_DOUBLE_EQ(parse_deck(deck("1.600000000e-03,"), "ok.k").time.end_time, 1.6e-3);
}

// A free *MAT_RIGID plate of 13 mg resting on a steel sphere that rests on
// the floor: the shared step took the plate for infinitely heavy, and the
// plate went unstable on the stiff sphere (its energy grew without bound).
// The step now bounds what a contact force moves on a rigid body
// (1/M + d^2/I_min).
TEST_F(BadInput, LightRigidBodyOnAStiffSphereStaysStable) {
  const std::string text = R"(*KEYWORD
*CONTROL_TERMINATION
2.0e-3
*DATABASE_GLSTAT
1.0e-4
*MAT_RIGID
1,7850.0,2.0e11,0.3
0,0,0
*SECTION_SHELL
1,2
1.0e-6
*PART
plate
1,1,1
*MAT_ELASTIC
2,7850.0,2.0e11,0.3
*PART
ball
2,0,2
*NODE
1,-0.02,-0.02,0.0200005
2,0.02,-0.02,0.0200005
3,0.02,0.02,0.0200005
4,-0.02,0.02,0.0200005
10,0.0,0.0,0.01
*ELEMENT_SHELL
1,1,1,2,3,4
*ELEMENT_DISCRETE_SPHERE
10,2,0,0,0.01
*RIGIDWALL_PLANAR
0
0,0,0,0,0,1
*LOAD_BODY_Z
0,9.81
*DEFINE_DE_TO_SURFACE_COUPLING
2,1,3,1
0.0,0.0,0.0,100,0,0,0
*END
)";
  const Summary s = run(text, dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  // The plate's weight is 1.2e-4 N; resting, its kinetic energy stays far
  // below 1e-9 J (a stiff contact: overlaps of 1e-11 m).
  const std::vector<std::string> rows = split(slurp(dir / "glstat.csv"), '\n');
  const std::vector<std::string> head = split(rows[0], ',');
  const size_t fe_ke =
      static_cast<size_t>(std::find(head.begin(), head.end(), "fe_kinetic_energy") - head.begin());
  double worst = 0.0;
  for (size_t r = 1; r < rows.size(); ++r) worst = std::max(worst, std::stod(split(rows[r], ',')[fe_ke]));
  EXPECT_LT(worst, 1e-9) << "the plate gained energy: an unstable step";
}

// A sphere 0.5 mm inside a coupled belt (its thickness counts) was launched
// without a word.
TEST_F(BadInput, SphereInsideACoupledSurfaceIsReported) {
  auto text = [](const std::string& extra) {
    return std::string(R"(*KEYWORD
*CONTROL_TERMINATION
1.0e-2
*MAT_RIGID
1,7850.0,2.0e11,0.3
1,7,7
*SECTION_SHELL
1,2
1.0e-3
*PART
belt
1,1,1
*MAT_ELASTIC
2,2500.0,1.0e7,0.3
*PART
grain
2,0,2
*NODE
1,-0.05,-0.05,0.0
2,0.05,-0.05,0.0
3,0.05,0.05,0.0
4,-0.05,0.05,0.0
10,0.0,0.0,0.01
*ELEMENT_SHELL
1,1,1,2,3,4
*ELEMENT_DISCRETE_SPHERE
10,2,0,0,0.01
*DEFINE_DE_TO_SURFACE_COUPLING
2,1,3,1
)") + extra +
           "*END\n";
  };
  std::string said;
  const Summary s = run_logged(text(""), dir, said);
  EXPECT_EQ(s.status, "ok") << s.message;
  EXPECT_TRUE(contains(said,
                       "demfem: warning: 1 initial overlap of spheres with coupled surfaces deeper than "
                       "PENTOL = 1 % of the radius; the deepest: node 10 overlaps the surface of FE part 1 "
                       "by 0.0005 (5 % of its radius"))
      << said;
  const Summary r = run(text("*DEMFEM_DE_MODEL\n0,1.0,0.0,0.0,0.0,1\n"), dir);
  EXPECT_EQ(r.status, "error");
  EXPECT_TRUE(contains(r.message, "node 10 overlaps the surface of FE part 1")) << r.message;
  EXPECT_TRUE(contains(r.message, "PENCHK = 1")) << r.message;
}

}  // namespace
}  // namespace demfem::io
