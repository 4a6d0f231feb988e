// Checks *DEMFEM_SERVO (io/src/coupling_keywords.cpp): the fields land in
// WorldModel::servos with the part and curve resolved, a deck with a servo
// runs and ends on its target force, and bad cards are refused naming
// file, line and field.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "demfem/io/deck.hpp"
#include "demfem/world/world.hpp"
#include "support/deck_text.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

// A sphere of part 2 on the floor, a rigid plate (part 1) 0.1 mm above it,
// coupled; curve 5; the servo card is appended (line 45 on).
Lines base() {
  return {
      "*KEYWORD",                        // 1
      "*CONTROL_TERMINATION",            // 2
      "0.3",                             // 3
      "*CONTROL_DISCRETE_ELEMENT",       // 4
      "0.5,0.0,0.0,0.0,-1.0e4",          // 5
      "*MAT_RIGID",                      // 6
      "1,7850.0,2.0e11,0.3",             // 7
      "1,4,7",                           // 8
      "*SECTION_SHELL",                  // 9
      "1,2",                             // 10
      "1.0e-3",                          // 11
      "*PART",                           // 12
      "platen",                          // 13
      "1,1,1",                           // 14
      "*MAT_ELASTIC",                    // 15
      "2,2500.0,1.0e7,0.3",              // 16
      "*PART",                           // 17
      "ball",                            // 18
      "2,0,2",                           // 19
      "*NODE",                           // 20
      "1,-0.02,-0.02,0.0101",            // 21
      "2,0.02,-0.02,0.0101",             // 22
      "3,0.02,0.02,0.0101",              // 23
      "4,-0.02,0.02,0.0101",             // 24
      "10,0.0,0.0,0.005",                // 25
      "*ELEMENT_SHELL",                  // 26
      "1,1,1,2,3,4",                     // 27
      "*ELEMENT_DISCRETE_SPHERE",        // 28
      "10,2,0,0,0.005",                  // 29
      "*RIGIDWALL_PLANAR",               // 30
      "0",                               // 31
      "0,0,0,0,0,1",                     // 32
      "*DEFINE_DE_TO_SURFACE_COUPLING",  // 33
      "2,1,3,1",                         // 34
      "0.0,0.0,0.5",                     // 35
      "1.0,0.0",                         // 36
      "*DEFINE_CURVE",                   // 37
      "5",                               // 38
      "0,1",                             // 39
      "1,1",                             // 40
      "*DATABASE_GLSTAT",                // 41
      "0.01",                            // 42
      "*TITLE",                          // 43
      "servo",                           // 44
  };
}

Lines with_servo(const std::string& card) {
  Lines l = base();
  l.push_back("*DEMFEM_SERVO");  // 45
  l.push_back(card);             // 46
  l.push_back("*END");
  return l;
}

TEST(DeckServo, FieldsLandWithThePartAndCurveResolved) {
  const world::WorldModel m = parse_deck(join(with_servo("1,3,5,2.0,1.0e-2,0.5")), "servo.k");
  ASSERT_EQ(m.servos.size(), 1u);
  const world::ServoDefinition& s = m.servos[0];
  EXPECT_EQ(s.part_id, 1);
  EXPECT_EQ(s.part, m.fem.part_index(1));
  EXPECT_EQ(s.dof, 3);
  EXPECT_EQ(s.curve, 0);
  EXPECT_DOUBLE_EQ(s.scale, 2.0);
  EXPECT_DOUBLE_EQ(s.gain, 1e-2);
  EXPECT_DOUBLE_EQ(s.vmax, 0.5);
  // LCID blank: constant 1.
  EXPECT_EQ(parse_deck(join(with_servo("1,3,,2.0,1.0e-2,0.5")), "servo.k").servos[0].curve, -1);
}

// The deck's servo presses the plate on the sphere to SF = 2 N: after
// 10 tau (tau = 2 / (GAIN K) = 0.02 s) the force is 2 N within 1e-3.
TEST(DeckServo, TheDecksPlatenEndsOnItsTargetForce) {
  world::World w(parse_deck(join(with_servo("1,3,5,2.0,1.0e-2,0.5")), "servo.k"));
  while (!w.finished()) ASSERT_EQ(w.step(), Status::Ok) << w.last_error();
  EXPECT_NEAR(w.servo_force(0) / 2.0, 1.0, 1e-3);
}

TEST(DeckServo, BadCardsNameTheLineAndField) {
  auto error = [](const std::string& card) { return error_of(with_servo(card)); };
  std::string e = error("1,3,5,2.0,0.0,0.5");
  EXPECT_TRUE(contains(e, "bad.k:46: *DEMFEM_SERVO: servo of part 1: field GAIN must be positive")) << e;
  e = error("1,3,5,2.0,1e-2,");
  EXPECT_TRUE(contains(e, "field VMAX must be positive")) << e;
  e = error("1,6,5,2.0,1e-2,0.5");
  EXPECT_TRUE(contains(e, "field DOF must be 1, 2 or 3")) << e;
  e = error("0,3,5,2.0,1e-2,0.5");
  EXPECT_TRUE(contains(e, "field PID must be a positive part id")) << e;
  e = error("7,3,5,2.0,1e-2,0.5");
  EXPECT_TRUE(contains(e, "bad.k:46")) << e;
  EXPECT_TRUE(contains(e, "part 7 is not an FE part")) << e;
  e = error("1,3,9,2.0,1e-2,0.5");
  EXPECT_TRUE(contains(e, "curve 9")) << e;
  e = error("1,3,5,2.0,1e-2,0.5,7");
  EXPECT_TRUE(contains(e, "bad.k:46")) << e;
}

}  // namespace
}  // namespace demfem::io
