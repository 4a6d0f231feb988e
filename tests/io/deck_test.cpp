// Checks io/src/deck.cpp: every supported keyword read into the model and
// the spheres, and the errors naming file, line and keyword.
#include "demfem/io/deck.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"

namespace demfem::io {
namespace {

// Right-justifies each value in its column width (LS-DYNA fixed format).
std::string fixed_card(const std::vector<std::pair<std::string, int>>& fields) {
  std::string s;
  for (const auto& [value, width] : fields)
    s += std::string(static_cast<size_t>(width) - value.size(), ' ') + value;
  return s;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string full_deck() {
  return join({
      "*KEYWORD",
      "$ every keyword demfem reads",
      "*TITLE",
      "unit deck",
      "*CONTROL_TERMINATION",
      "0.5",
      "*CONTROL_TIMESTEP",
      "1.0e-5,0.8",
      "*CONTROL_DISCRETE_ELEMENT",
      "$    NDAMP     TDAMP      FRIC     FRICR     NORMK    SHEARK       CAP     MXNSC",
      "       0.2       0.1       0.4      0.05    -300.0       0.5         1        12",
      "0.072,0.01,20.0",
      "*DEMFEM_DE_MODEL",
      "1,0.6,0.15,0.5",
      "*DEMFEM_DOMAIN",
      "-1.0,1.0,-2.0,2.0,0.0,3.0,1,0,1",
      "*DATABASE_GLSTAT",
      "1.0e-3",
      "*DATABASE_BINARY_D3PLOT",
      "2.0e-3",
      "*MAT_ELASTIC",
      "1,2500.0,1.0e7,0.3",
      "*MAT_ELASTIC_TITLE",
      "glass",
      "2,3.0+3,6.0e10,0.25",
      "*SECTION_SOLID",
      "1,0",
      "*PART",
      "spheres",
      "1,1,1",
      "*PART",
      "beads",
      "2,1,2",
      "*NODE",
      fixed_card({{"1", 8}, {"0.0", 16}, {"0.0", 16}, {"0.5", 16}}),
      fixed_card({{"2", 8}, {"0.1", 16}, {"0.0", 16}, {"0.5", 16}}),
      "3,0.2,0.0,0.5",
      "4,0.3,0.1,0.6",
      "*ELEMENT_DISCRETE_SPHERE",
      fixed_card({{"1", 8}, {"1", 8}, {"1.0e-3", 16}, {"2.0e-9", 16}, {"0.01", 16}}),
      "2,1,0.0,0.0,0.02",
      "*ELEMENT_DISCRETE_SPHERE_VOLUME",
      "3,2,4.0e-6,1.6e-12,0.01",
      "4,2,0.0,0.0,0.01",
      "*INITIAL_VELOCITY_NODE",
      "2,1.0,-2.0,3.0,0.0,0.0,10.0",
      "*LOAD_BODY_Z",
      "1,9.81",
      "*DEFINE_CURVE",
      "$ LCID SIDR SFA SFO OFFA OFFO",
      "1,0,2.0,3.0,0.5,1.0",
      "0.0,0.0",
      "1.0,1.0",
      "*SET_NODE_LIST",
      "7",
      "3,4",
      "*RIGIDWALL_PLANAR",
      "0",
      "0.0,0.0,0.0,0.0,0.0,2.0,0.3",
      "*RIGIDWALL_PLANAR_ID",
      "5,side",
      "7",
      "1.0,0.0,0.0,-1.0,0.0,0.0,1.0",
      "*CONTROL_ENERGY",  // line 64: unsupported
      "2,2",
      "*DATABASE_NODOUT",  // line 66: unsupported
      "1.0e-3",
      "*END",
      "*NODE",
      "this is after *END and ignored",
  });
}

TEST(Deck, TitleControlsAndOutputs) {
  const world::WorldModel d = parse_deck(full_deck(), "full.k");
  EXPECT_EQ(d.title, "unit deck");
  EXPECT_DOUBLE_EQ(d.time.end_time, 0.5);
  EXPECT_DOUBLE_EQ(d.time.dtinit, 1e-5);
  EXPECT_DOUBLE_EQ(d.time.tssfac, 0.8);
  EXPECT_DOUBLE_EQ(d.output.glstat_dt, 1e-3);
  EXPECT_DOUBLE_EQ(d.output.d3plot_dt, 2e-3);
}

TEST(Deck, DiscreteElementControlAndModel) {
  const DeControl& de = parse_deck(full_deck(), "full.k").dem.de;
  EXPECT_DOUBLE_EQ(de.ndamp, 0.2);
  EXPECT_DOUBLE_EQ(de.tdamp, 0.1);
  EXPECT_DOUBLE_EQ(de.fric, 0.4);
  EXPECT_DOUBLE_EQ(de.fricr, 0.05);
  EXPECT_DOUBLE_EQ(de.normk, -300.0);
  EXPECT_DOUBLE_EQ(de.sheark, 0.5);
  EXPECT_EQ(de.cap, 1);
  EXPECT_EQ(de.mxnsc, 12);
  EXPECT_DOUBLE_EQ(de.gamma, 0.072);
  EXPECT_DOUBLE_EQ(de.capvol, 0.01);
  EXPECT_DOUBLE_EQ(de.capang, 20.0);
  EXPECT_TRUE(de.capillary());
  EXPECT_EQ(de.law, NormalLaw::Hertz);
  EXPECT_DOUBLE_EQ(de.cor, 0.6);
  EXPECT_DOUBLE_EQ(de.frict, 0.15);
  EXPECT_DOUBLE_EQ(parse_deck(full_deck(), "full.k").dem.skin_fraction, 0.5);
}

TEST(Deck, Domain) {
  const Domain& dom = parse_deck(full_deck(), "full.k").dem.domain;
  EXPECT_TRUE(dom.bounded);
  EXPECT_EQ(dom.lo.x, -1.0);
  EXPECT_EQ(dom.hi.x, 1.0);
  EXPECT_EQ(dom.lo.y, -2.0);
  EXPECT_EQ(dom.hi.y, 2.0);
  EXPECT_EQ(dom.lo.z, 0.0);
  EXPECT_EQ(dom.hi.z, 3.0);
  EXPECT_TRUE(dom.periodic[0]);
  EXPECT_FALSE(dom.periodic[1]);
  EXPECT_TRUE(dom.periodic[2]);
}

TEST(Deck, MaterialsAndParts) {
  const Model m = parse_deck(full_deck(), "full.k").dem;
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].id, 1);
  EXPECT_DOUBLE_EQ(m.materials[0].density, 2500.0);
  EXPECT_DOUBLE_EQ(m.materials[0].youngs, 1e7);
  EXPECT_DOUBLE_EQ(m.materials[0].poisson, 0.3);
  EXPECT_EQ(m.materials[1].id, 2);
  EXPECT_DOUBLE_EQ(m.materials[1].density, 3000.0);  // "3.0+3"
  EXPECT_DOUBLE_EQ(m.materials[1].youngs, 6e10);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].id, 1);
  EXPECT_EQ(m.parts[0].title, "spheres");
  EXPECT_EQ(m.parts[0].material, 0);
  EXPECT_EQ(m.parts[1].id, 2);
  EXPECT_EQ(m.parts[1].material, 1);
}

TEST(Deck, SpheresMassInertiaAndVelocity) {
  const world::WorldModel d = parse_deck(full_deck(), "full.k");
  const Particles& p = d.spheres;
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p.id, (std::vector<int64_t>{1, 2, 3, 4}));
  EXPECT_EQ(p.part, (std::vector<int32_t>{0, 0, 1, 1}));
  // 1: mass and inertia as given
  EXPECT_DOUBLE_EQ(p.mass(0), 1e-3);
  EXPECT_DOUBLE_EQ(p.inertia(0), 2e-9);
  EXPECT_DOUBLE_EQ(p.radius[0], 0.01);
  EXPECT_DOUBLE_EQ(p.x[0].z, 0.5);
  // 2: zero mass -> 4/3 pi r^3 rho = 4/3 pi 8e-6 2500 = 0.08377580 kg, inertia 2/5 m r^2
  const double m2 = 4.0 / 3.0 * std::numbers::pi * 8e-6 * 2500.0;
  EXPECT_NEAR(p.mass(1), m2, 1e-15);
  EXPECT_NEAR(p.mass(1), 0.0837758041, 1e-10);
  EXPECT_NEAR(p.inertia(1), 0.4 * m2 * 4e-4, 1e-18);
  EXPECT_DOUBLE_EQ(p.inv_mass[1], 1.0 / p.mass(1));
  EXPECT_DOUBLE_EQ(p.x[1].x, 0.1);
  // 3: _VOLUME: mass = VOLUME RO = 4e-6 * 3000, inertia = INERTIA RO = 1.6e-12 * 3000
  EXPECT_NEAR(p.mass(2), 0.012, 1e-15);
  EXPECT_NEAR(p.inertia(2), 4.8e-9, 1e-21);
  // 4: _VOLUME with zeros: 4/3 pi 1e-6 3000
  const double m4 = 4.0 / 3.0 * std::numbers::pi * 1e-6 * 3000.0;
  EXPECT_NEAR(p.mass(3), m4, 1e-15);
  EXPECT_NEAR(p.inertia(3), 0.4 * m4 * 1e-4, 1e-18);
  EXPECT_DOUBLE_EQ(p.x[3].y, 0.1);
  EXPECT_DOUBLE_EQ(p.x[3].z, 0.6);
  // *INITIAL_VELOCITY_NODE on node 2 only
  EXPECT_DOUBLE_EQ(p.v[1].x, 1.0);
  EXPECT_DOUBLE_EQ(p.v[1].y, -2.0);
  EXPECT_DOUBLE_EQ(p.v[1].z, 3.0);
  EXPECT_DOUBLE_EQ(p.w[1].z, 10.0);
  EXPECT_EQ(norm2(p.v[0]), 0.0);
  EXPECT_EQ(norm2(p.v[2]), 0.0);
}

TEST(Deck, BodyLoadAndCurve) {
  const Loading m = parse_deck(full_deck(), "full.k").loading;
  ASSERT_EQ(m.curves.size(), 1u);
  const Curve& c = m.curves[0];
  EXPECT_EQ(c.id, 1);
  // abscissa SFA (A + OFFA) = 2 (0 + 0.5), 2 (1 + 0.5); ordinate SFO (O + OFFO) = 3 (0 + 1), 3 (1 + 1)
  EXPECT_EQ(c.abscissa, (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(c.ordinate, (std::vector<double>{3.0, 6.0}));
  ASSERT_EQ(m.body_loads.size(), 1u);
  EXPECT_EQ(m.body_loads[0].axis, 2);
  EXPECT_EQ(m.body_loads[0].curve, 0);
  EXPECT_DOUBLE_EQ(m.body_loads[0].scale, 9.81);
  // positive SF pulls toward -z: -9.81 * curve(2) = -9.81 * 4.5
  const Vec3 g = m.body_acceleration(2.0);
  EXPECT_NEAR(g.z, -44.145, 1e-12);
  EXPECT_EQ(g.x, 0.0);
  EXPECT_EQ(g.y, 0.0);
}

TEST(Deck, WallsNormalTailToHeadAndNodeSet) {
  const Model m = parse_deck(full_deck(), "full.k").dem;
  ASSERT_EQ(m.walls.size(), 2u);
  const PlanarWall& floor = m.walls[0];
  EXPECT_EQ(floor.point.z, 0.0);
  EXPECT_DOUBLE_EQ(floor.normal.x, 0.0);
  EXPECT_DOUBLE_EQ(floor.normal.z, 1.0);  // (0,0,0) -> (0,0,2), normalised
  EXPECT_DOUBLE_EQ(floor.fric, 0.3);
  EXPECT_TRUE(floor.nodes.empty());
  const PlanarWall& side = m.walls[1];
  EXPECT_DOUBLE_EQ(side.point.x, 1.0);
  EXPECT_DOUBLE_EQ(side.normal.x, -1.0);  // (1,0,0) -> (-1,0,0)
  EXPECT_DOUBLE_EQ(side.fric, 1.0);
  EXPECT_EQ(side.nodes, (std::vector<int64_t>{3, 4}));
}

TEST(Deck, UnknownKeywordsInOneWarning) {
  const world::WorldModel d = parse_deck(full_deck(), "full.k");
  ASSERT_EQ(d.warnings.size(), 1u);
  const std::string& w = d.warnings[0];
  EXPECT_TRUE(contains(w, "ignored 2 ")) << w;
  EXPECT_TRUE(contains(w, "*CONTROL_ENERGY (line 64)")) << w;
  EXPECT_TRUE(contains(w, "*DATABASE_NODOUT (line 66)")) << w;
}

// A minimal valid deck; tests replace one line to make it wrong.
std::vector<std::string> minimal() {
  return {
      "*KEYWORD",                  // 1
      "*CONTROL_TERMINATION",      // 2
      "1.0",                       // 3
      "*MAT_ELASTIC",              // 4
      "1,2500,1e7,0.3",            // 5
      "*PART",                     // 6
      "p",                         // 7
      "1,0,1",                     // 8
      "*NODE",                     // 9
      "1,0,0,0",                   // 10
      "2,0.1,0,0",                 // 11
      "*ELEMENT_DISCRETE_SPHERE",  // 12
      "1,1,0,0,0.01",              // 13
      "2,1,0,0,0.01",              // 14
      "*DEFINE_CURVE",             // 15
      "1",                         // 16
      "0,1",                       // 17
      "*LOAD_BODY_Z",              // 18
      "1,9.81",                    // 19
      "*END",                      // 20
  };
}

std::string error_with(int line, const std::string& text) {
  std::vector<std::string> lines = minimal();
  lines.at(static_cast<size_t>(line - 1)) = text;
  try {
    parse_deck(join(lines), "bad.k");
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::InvalidInput);
    return e.what();
  }
  ADD_FAILURE() << "no error for line " << line << " = '" << text << "'";
  return {};
}

TEST(DeckErrors, MinimalDeckIsValid) {
  const world::WorldModel d = parse_deck(join(minimal()), "ok.k");
  EXPECT_EQ(d.spheres.size(), 2u);
  EXPECT_TRUE(d.warnings.empty());
  // defaults of what it leaves out
  EXPECT_DOUBLE_EQ(d.dem.de.normk, 0.01);
  EXPECT_DOUBLE_EQ(d.dem.de.sheark, 2.0 / 7.0);
  EXPECT_EQ(d.dem.de.law, NormalLaw::Linear);
  EXPECT_DOUBLE_EQ(d.time.tssfac, 0.9);
  EXPECT_FALSE(d.dem.domain.bounded);
  EXPECT_DOUBLE_EQ(d.loading.body_acceleration(0.0).z, -9.81);
}

TEST(DeckErrors, MissingNode) {
  const std::string msg = error_with(13, "9,1,0,0,0.01");
  EXPECT_TRUE(contains(msg, "bad.k:13: *ELEMENT_DISCRETE_SPHERE")) << msg;
  EXPECT_TRUE(contains(msg, "node 9")) << msg;
}

TEST(DeckErrors, UndefinedPart) {
  const std::string msg = error_with(14, "2,5,0,0,0.01");
  EXPECT_TRUE(contains(msg, "bad.k:14: *ELEMENT_DISCRETE_SPHERE")) << msg;
  EXPECT_TRUE(contains(msg, "part 5")) << msg;
}

TEST(DeckErrors, UndefinedMaterial) {
  const std::string msg = error_with(8, "1,0,8");
  EXPECT_TRUE(contains(msg, "bad.k:8: *PART")) << msg;
  EXPECT_TRUE(contains(msg, "material 8")) << msg;
}

TEST(DeckErrors, UndefinedCurve) {
  const std::string msg = error_with(19, "4,9.81");
  EXPECT_TRUE(contains(msg, "bad.k:19: *LOAD_BODY_Z")) << msg;
  EXPECT_TRUE(contains(msg, "curve 4")) << msg;
}

TEST(DeckErrors, NegativeRadius) {
  const std::string msg = error_with(13, "1,1,0,0,-0.01");
  EXPECT_TRUE(contains(msg, "bad.k:13: *ELEMENT_DISCRETE_SPHERE")) << msg;
  EXPECT_TRUE(contains(msg, "RADIUS")) << msg;
}

TEST(DeckErrors, NanField) {
  const std::string msg = error_with(11, "2,nan,0,0");
  EXPECT_TRUE(contains(msg, "bad.k:11: *NODE")) << msg;
  EXPECT_TRUE(contains(msg, "field X")) << msg;
}

TEST(DeckErrors, MalformedFixedField) {
  const std::string msg = error_with(5, "         1    2500.0      1e7x       0.3");
  EXPECT_TRUE(contains(msg, "bad.k:5: *MAT_ELASTIC")) << msg;
  EXPECT_TRUE(contains(msg, "field E")) << msg;
}

TEST(DeckErrors, ZeroEndTime) {
  const std::string msg = error_with(3, "0.0");
  EXPECT_TRUE(contains(msg, "bad.k:3: *CONTROL_TERMINATION")) << msg;
  EXPECT_TRUE(contains(msg, "ENDTIM")) << msg;
}

TEST(DeckErrors, MissingTermination) {
  std::vector<std::string> lines = minimal();
  lines.erase(lines.begin() + 1, lines.begin() + 3);
  try {
    parse_deck(join(lines), "noend.k");
    ADD_FAILURE() << "no error without *CONTROL_TERMINATION";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(contains(msg, "noend.k")) << msg;
    EXPECT_TRUE(contains(msg, "*CONTROL_TERMINATION")) << msg;
    EXPECT_TRUE(contains(msg, "ENDTIM")) << msg;
  }
}

TEST(DeckErrors, DuplicateNodeAndSphere) {
  std::string msg = error_with(11, "1,0.1,0,0");
  EXPECT_TRUE(contains(msg, "bad.k:11: *NODE")) << msg;
  EXPECT_TRUE(contains(msg, "node 1")) << msg;
  msg = error_with(14, "1,1,0,0,0.01");
  EXPECT_TRUE(contains(msg, "bad.k:14: *ELEMENT_DISCRETE_SPHERE")) << msg;
}

TEST(DeckErrors, WallWithUndefinedNodeSet) {
  std::vector<std::string> lines = minimal();
  lines.insert(lines.end() - 1, {"*RIGIDWALL_PLANAR", "3", "0,0,0,0,0,1"});  // lines 20-22
  try {
    parse_deck(join(lines), "bad.k");
    ADD_FAILURE() << "no error for an undefined node set";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(contains(msg, "bad.k:21: *RIGIDWALL_PLANAR")) << msg;
    EXPECT_TRUE(contains(msg, "node set 3")) << msg;
  }
}

TEST(DeckErrors, WallWithZeroNormal) {
  std::vector<std::string> lines = minimal();
  lines.insert(lines.end() - 1, {"*RIGIDWALL_PLANAR", "0", "1,1,1,1,1,1"});
  try {
    parse_deck(join(lines), "bad.k");
    ADD_FAILURE() << "no error for a zero wall normal";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "bad.k:22: *RIGIDWALL_PLANAR")) << e.what();
  }
}

TEST(DeckFile, ReadFromFileAndMissingFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("demfem_deck_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "full.k").string();
  {
    std::ofstream out(path);
    out << full_deck();
  }
  const world::WorldModel d = read_deck(path);
  EXPECT_EQ(d.spheres.size(), 4u);
  EXPECT_EQ(d.title, "unit deck");
  const std::string missing = (dir / "nope.k").string();
  try {
    read_deck(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::IoError);
    EXPECT_TRUE(contains(e.what(), missing)) << e.what();
  }
  // errors from a file name the file's path
  {
    std::ofstream out(path);
    std::vector<std::string> lines = minimal();
    lines[12] = "9,1,0,0,0.01";
    out << join(lines);
  }
  try {
    read_deck(path);
    ADD_FAILURE() << "no error for a missing node";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), path + ":13: *ELEMENT_DISCRETE_SPHERE")) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace demfem::io

namespace demfem::io {
namespace {

// A blank heading card of *PART is a heading, not spacing (LS-DYNA reads a
// blank line as a card of defaults); blank lines before a keyword are spacing.
TEST(Deck, BlankPartHeadingAndSpacingLines) {
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n1.0\n\n"
      "*MAT_ELASTIC\n1,2500,1e7,0.3\n"
      "*PART\n\n1,0,1\n\n\n"
      "*NODE\n1,0,0,0\n\n2,0.1,0,0\n"
      "*ELEMENT_DISCRETE_SPHERE\n1,1,0,0,0.01\n2,1,0,0,0.01\n\n*END\n";
  const world::WorldModel d = parse_deck(deck, "blank.k");
  ASSERT_EQ(d.dem.parts.size(), 1u);
  EXPECT_EQ(d.dem.parts[0].id, 1);
  EXPECT_EQ(d.dem.parts[0].title, "");
  ASSERT_EQ(d.spheres.size(), 2u);
  EXPECT_DOUBLE_EQ(d.spheres.x[1].x, 0.1);
}

}  // namespace
}  // namespace demfem::io
