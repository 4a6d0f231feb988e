// Checks io/src/run_case.cpp, states_h5.cpp, glstat.cpp and rbforc.cpp with
// FE structures: the example decks of examples/fe_parts run with `demfem
// run`'s library call, write the nodes and shells beside the spheres, the FE
// energies and the rigid-part resultants.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <string>
#include <vector>

#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

std::string example(const std::string& name) {
  return std::string(DEMFEM_SOURCE_DIR) + "/examples/fe_parts/" + name;
}

std::vector<double> column(const std::vector<std::string>& lines, const std::string& name) {
  const std::vector<std::string> header = split(lines[0], ',');
  size_t c = 0;
  while (c < header.size() && header[c] != name) ++c;
  std::vector<double> out;
  if (c == header.size()) return out;
  for (size_t r = 1; r < lines.size(); ++r) out.push_back(std::stod(split(lines[r], ',')[c]));
  return out;
}

using RunCaseFem = TempDir;

TEST_F(RunCaseFem, RigidBoxFallsAsAFreeBodyAndReportsItsResultant) {
  const Summary s = run_case(read_deck(example("rigid_box.k")), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.particles, 0);
  EXPECT_EQ(s.fe_elements, 96);
  EXPECT_EQ(s.rigid_bodies, 1);
  // The last state: the node mean is the centre of the symmetric box, which
  // falls freely from (0.1, 0.1, 0.6) thrown at 0.5 m/s along x (leapfrog is
  // exact for a constant force).
  const hid_t file = H5Fopen((dir / "states.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::string last = "/states/000030/";
  const std::vector<double> t = read_all<double>(file, last + "time", H5T_NATIVE_DOUBLE, 1);
  const Dataset nodes = shape(file, last + "nodes/position");
  ASSERT_EQ(nodes.rank, 2);
  ASSERT_EQ(nodes.dims[0], 98u);
  const std::vector<double> x = read_all<double>(file, last + "nodes/position", H5T_NATIVE_DOUBLE, 98 * 3);
  const Dataset conn = shape(file, last + "shells/connectivity");
  EXPECT_EQ(conn.dims[0], 96u);
  EXPECT_EQ(conn.dims[1], 4u);
  EXPECT_EQ(shape(file, last + "shells/stress").dims[1], 6u);
  EXPECT_EQ(shape(file, last + "shells/strain").dims[1], 6u);
  const std::vector<int64_t> ids =
      read_all<int64_t>(file, last + "shells/connectivity", H5T_NATIVE_INT64, 96 * 4);
  H5Fclose(file);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0], 0.3, 1e-12);
  double cx = 0.0, cz = 0.0;
  for (size_t i = 0; i < 98; ++i) {
    cx += x[3 * i] / 98.0;
    cz += x[3 * i + 2] / 98.0;
  }
  EXPECT_NEAR(cx, 0.1 + 0.5 * 0.3, 1e-9);
  EXPECT_NEAR(cz, 0.6 - 0.5 * 9.81 * 0.3 * 0.3, 1e-9);
  for (int64_t id : ids) EXPECT_TRUE(id >= 1 && id <= 98) << "connectivity holds node ids";
  // Free flight: no load on the part but gravity, which rbforc leaves out.
  const std::vector<std::string> rb = split(slurp(dir / "rbforc.csv"), '\n');
  ASSERT_GE(rb.size(), 3u);
  EXPECT_EQ(rb[0], "time,pid,fx,fy,fz,mx,my,mz");
  for (const std::string& row : {rb[1], rb.back()}) {
    const std::vector<std::string> f = split(row, ',');
    ASSERT_EQ(f.size(), 8u);
    EXPECT_EQ(f[1], "1");
    for (size_t c = 2; c < 8; ++c) EXPECT_EQ(std::stod(f[c]), 0.0) << row;
  }
  // rbdout.csv: the centre of mass on the projectile's path; the velocity
  // is the leapfrog one, half a step before t (DTINIT 1e-4).
  const std::vector<std::string> rd = split(slurp(dir / "rbdout.csv"), '\n');
  ASSERT_EQ(rd.size(), rb.size());
  EXPECT_EQ(rd[0], "time,pid,x,y,z,vx,vy,vz,wx,wy,wz");
  {
    const std::vector<std::string> f = split(rd.back(), ',');
    ASSERT_EQ(f.size(), 11u);
    const double tl = std::stod(f[0]);
    EXPECT_NEAR(std::stod(f[2]), 0.1 + 0.5 * tl, 1e-9);
    EXPECT_NEAR(std::stod(f[4]), 0.6 - 0.5 * 9.81 * tl * tl, 1e-9);
    EXPECT_NEAR(std::stod(f[5]), 0.5, 1e-9);
    EXPECT_NEAR(std::stod(f[7]), -9.81 * (tl - 0.5e-4), 1e-9);
  }
  // The energy balance: kinetic - external work = the initial kinetic energy.
  const std::vector<std::string> g = split(slurp(dir / "glstat.csv"), '\n');
  const std::vector<double> ke = column(g, "fe_kinetic_energy"), ext = column(g, "fe_external_work");
  ASSERT_EQ(ke.size(), ext.size());
  ASSERT_GT(ke.size(), 2u);
  EXPECT_NEAR(ke.back() - ext.back(), ke.front(), 1e-6 * ke.back());
}

TEST_F(RunCaseFem, BalloonInflatesAndItsEnergyBalanceCloses) {
  const Summary s = run_case(read_deck(example("balloon.k")), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.fe_elements, 384);
  EXPECT_FALSE(fs::exists(dir / "rbforc.csv")) << "no rigid part, no rbforc.csv";
  const std::vector<std::string> g = split(slurp(dir / "glstat.csv"), '\n');
  const std::vector<double> in = column(g, "fe_internal_energy"), ke = column(g, "fe_kinetic_energy"),
                            ext = column(g, "fe_external_work"), damp = column(g, "fe_damping_energy");
  ASSERT_FALSE(in.empty());
  EXPECT_GT(in.back(), 0.0);
  EXPECT_LT(std::abs(in.back() + ke.back() + damp.back() - ext.back()), 0.01 * ext.back());
  const std::string xdmf = slurp(dir / "states.xdmf");
  EXPECT_TRUE(contains(xdmf, "TopologyType=\"Quadrilateral\""));
  EXPECT_TRUE(contains(xdmf, "states.h5:/states/000000/shells/topology"));
  EXPECT_TRUE(contains(xdmf, "AttributeType=\"Tensor6\""));
  EXPECT_FALSE(contains(xdmf, "Polyvertex")) << "no spheres: no particle grid";
}

TEST_F(RunCaseFem, SpheresBesideStructuresShareTheStepAndTheStates) {
  const Summary s = run_case(read_deck(example("side_by_side.k")), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.particles, 512);
  EXPECT_EQ(s.fe_elements, 96 + 384);
  const std::string xdmf = slurp(dir / "states.xdmf");
  EXPECT_TRUE(contains(xdmf, "CollectionType=\"Spatial\""));
  EXPECT_TRUE(contains(xdmf, "Polyvertex"));
  EXPECT_TRUE(contains(xdmf, "shells/stress"));
}

TEST_F(RunCaseFem, InvertedElementEndsTheRunWithItsId) {
  // A 1-element membrane whose node 1 is thrown through the opposite corner.
  const char* deck = R"(*KEYWORD
*CONTROL_TERMINATION
1.0
*MAT_ELASTIC
1,1000.0,1.0e6,0.3
*SECTION_SHELL
1,9
0.001
*PART
sheet
1,1,1
*NODE
1,0.0,0.0,0.0
2,1.0,0.0,0.0
3,1.0,1.0,0.0
4,0.0,1.0,0.0
*ELEMENT_SHELL
7,1,1,2,3,4
*INITIAL_VELOCITY_NODE
1,1.0e4,1.0e4,0.0
*END
)";
  const Summary s = run_case(parse_deck(deck, "inverted.k"), {dir.string(), false, nullptr});
  EXPECT_EQ(s.status, "error");
  EXPECT_TRUE(contains(s.message, "element 7")) << s.message;
  EXPECT_TRUE(fs::exists(dir / "states.h5"));
}

// deforc.csv: a row per discrete element per glstat output, its force and
// elongation; a pre-tensioned spring between two rigid plates, one held.
TEST_F(RunCaseFem, DiscreteElementsWriteTheirForcesToDeforc) {
  std::string d =
      "*KEYWORD\n*CONTROL_TERMINATION\n0.2\n*DATABASE_GLSTAT\n0.01\n"
      "*MAT_RIGID\n1,7800,2e11,0.3\n1,7,7\n*MAT_RIGID\n2,7800,2e11,0.3\n*SECTION_SHELL\n1,2\n0.01\n"
      "*PART\nheld\n1,1,1\n*PART\nfree\n2,1,2\n"
      "*NODE\n1,0,0,0\n2,0.1,0,0\n3,0.1,0.1,0\n4,0,0.1,0\n5,0,0,0.5\n6,0.1,0,0.5\n7,0.1,0.1,0.5\n8,0,0.1,0."
      "5\n"
      "*ELEMENT_SHELL\n1,1,1,2,3,4\n2,2,5,6,7,8\n"
      "*SECTION_DISCRETE\n3\n*MAT_SPRING_ELASTIC\n3,1.0e4\n*PART\nspring\n3,3,3\n"
      "*ELEMENT_DISCRETE\n11,3,3,7,0,1.0,0,0.002\n*END\n";
  const Summary s = run_case(parse_deck(d, "spring.k"), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  const std::vector<std::string> rows = split(slurp(dir / "deforc.csv"), '\n');
  ASSERT_GE(rows.size(), 10u);
  EXPECT_EQ(rows[0], "time,eid,force,elongation");
  const std::vector<std::string> first = split(rows[1], ',');
  ASSERT_EQ(first.size(), 4u);
  EXPECT_EQ(first[1], "11");
  EXPECT_NEAR(std::stod(first[3]), 0.002, 1e-12) << "OFFSET at t = 0";
  for (size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string> f = split(rows[r], ',');
    ASSERT_EQ(f.size(), 4u);
    EXPECT_NEAR(std::stod(f[2]), 1.0e4 * std::stod(f[3]), 1e-6) << rows[r];  // F = K d
  }
  // The free plate pulled toward the held one: the spring shortens.
  EXPECT_LT(std::stod(split(rows.back(), ',')[3]), 0.002);
}

}  // namespace
}  // namespace demfem::io
