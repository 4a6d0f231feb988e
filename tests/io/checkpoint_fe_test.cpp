// Checks the FE side of the checkpoint (fem::Structure::archive, the
// element blocks' and rigid bodies' lists, DeSurfaceCoupling::archive, the
// World's host surfaces, servos and radius expansion): a run of 2N steps
// and a run of N steps, a checkpoint, a World built from the checkpoint's
// deck and N more steps end in the same bits, and `demfem restart` ends in
// the whole run's glstat.csv, rcforc.csv and rbforc.csv, byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "checkpoint_support.hpp"
#include "demfem/io/checkpoint.hpp"
#include "demfem/io/deck.hpp"
#include "demfem/io/output.hpp"
#include "demfem/world/world.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;
using CheckpointFe = TempDir;

// A square of n x n quads, side `side`, at height z, its corner at (x0, 0):
// nodes id0 + 1 ..., elements eid0 + 1 ...; its edge nodes into a
// *SET_NODE_LIST `set`, its segments into *LOAD_SEGMENT cards of curve 1
// and scale `pressure` when not zero.
std::string square(int part, int id0, int eid0, double x0, double z, double side, int n, int set,
                   double pressure = 0.0) {
  auto id = [&](int i, int j) { return id0 + 1 + j * (n + 1) + i; };
  std::string s = "*NODE\n";
  char line[128];
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      std::snprintf(line, sizeof line, "%d,%.9g,%.9g,%.9g\n", id(i, j), x0 + side * i / n, side * j / n, z);
      s += line;
    }
  s += "*ELEMENT_SHELL\n";
  std::string loads = "*LOAD_SEGMENT\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      std::snprintf(line, sizeof line, "%d,%d,%d,%d,%d,%d\n", eid0 + 1 + j * n + i, part, id(i, j),
                    id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      s += line;
      std::snprintf(line, sizeof line, "1,%.9g,0,%d,%d,%d,%d\n", pressure, id(i, j), id(i + 1, j),
                    id(i + 1, j + 1), id(i, j + 1));
      loads += line;
    }
  if (pressure != 0.0) s += loads;
  s += "*SET_NODE_LIST\n" + std::to_string(set) + "\n";
  int on_card = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      if (i == 0 || j == 0 || i == n || j == n) {
        s += std::to_string(id(i, j)) + (++on_card % 8 == 0 ? "\n" : ",");
      }
  if (s.back() == ',') s.back() = '\n';
  s += "*BOUNDARY_SPC_SET\n" + std::to_string(set) + ",0,1,1,1,1,1,1\n";
  return s;
}

// Hertzian spheres with sliding and rolling friction poured (g = 100 m/s^2)
// onto a viscoelastic membrane (MAT_VISCOELASTIC, ELFORM 9, subcycled with
// K = 4) pressed down by a pressure, and onto a Belytschko-Tsay shell plate
// beside it; both clamped at their edges, both coupled with friction,
// rolling friction and damping: the membrane deforms under the spheres and
// the pressure, its shear relaxes, the shell bends, and the coupling's
// histories are live on both when the checkpoint is taken.
std::string drum_deck(const std::string& endtim) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + endtim +
                  "\n*CONTROL_SUBCYCLE\n4\n"
                  "*CONTROL_DISCRETE_ELEMENT\n0.3,0.3,0.4,0.05\n"
                  "*DEMFEM_DE_MODEL\n1,0.5,0.1\n"
                  "*MAT_ELASTIC\n1,2650.0,5.0e7,0.25\n*PART\nsand\n1,0,1\n"
                  "*MAT_VISCOELASTIC\n2,1100.0,2.0e7,1.0e6,2.0e5,200.0\n*SECTION_SHELL\n2,9\n2.0e-4\n"
                  "*PART\nmembrane\n2,2,2\n"
                  "*MAT_ELASTIC\n3,2700.0,2.0e8,0.3\n*SECTION_SHELL\n3,2\n4.0e-4\n*PART\nplate\n3,3,3\n"
                  "*DEFINE_CURVE\n1\n0.0,0.0\n0.01,1.0\n"
                  "*LOAD_BODY_Z\n0,100.0\n"
                  "*SET_PART_LIST\n9\n2,3\n"
                  "*DEFINE_DE_TO_SURFACE_COUPLING\n1,9,3,0\n0.5,0.1,0.2,20\n"
                  "*DATABASE_GLSTAT\n0.001\n"
                  "*DEMFEM_MEASURE_REGION\n1,1,0\n0.0015,0.0015,0.001,0.0105,0.0105,0.006\n"
                  "*DEMFEM_MEASURE_REGION\n2,1,0\n0.0155,0.0015,0.001,0.0245,0.0105,0.006\n"
                  "*DEMFEM_GENERATE\n1,25,0.8e-3,1.0e-3,3,1\n1,25,0.8e-3,1.0e-3,4,2\n";
  d += square(2, 0, 0, 0.0, 0.0, 0.012, 6, 1, 300.0);
  d += square(3, 100, 100, 0.014, 0.0, 0.012, 6, 2);
  return d + "*END\n";
}

TEST_F(CheckpointFe, MembraneAndShellUnderSpheresResumeExactly) {
  world::World probe(parse_deck(drum_deck("1.0"), "drum.k"));
  ASSERT_TRUE(probe.fem() != nullptr);
  ASSERT_EQ(probe.couplings().size(), 1u);
  run(probe, 4000);
  // Spheres on both surfaces (history live), the membrane's forces
  // subcycled, its shear relaxing, the shell bent.
  EXPECT_GT(probe.surface_contacts(), 8);
  const std::vector<coupling::SurfaceForce>& on = probe.couplings()[0].surface_forces();
  ASSERT_EQ(on.size(), 2u);
  EXPECT_LT(on[0].force.z, 0.0);  // the membrane (part 2) carries spheres
  EXPECT_LT(on[1].force.z, 0.0);  // and so does the plate (part 3)
  EXPECT_GT(probe.fem()->membrane_substeps(), 1);
  EXPECT_GT(probe.fem()->energies().internal, 0.0);
  expect_restart_exact(dir, drum_deck("1.0"), 4000);
}

TEST_F(CheckpointFe, MembraneAndShellResultFilesResumeByteForByte) {
  expect_result_files_resume(dir, drum_deck("0.03"), 4000);
}

TEST_F(CheckpointFe, ATumblingRigidBodyResumesExactly) {
  // examples/fe_parts/rigid_box.k: a rigid box thrown spinning about an axis
  // that is not a principal one, under gravity: its rotation, angular
  // momentum and nodes go on as in the whole run.
  const std::string deck = slurp(std::string(DEMFEM_SOURCE_DIR) + "/examples/fe_parts/rigid_box.k");
  world::World probe(parse_deck(deck, "box.k"));
  ASSERT_EQ(probe.fem()->rigid_bodies().size(), 1u);
  run(probe, 500);
  const Vec3 w = probe.fem()->rigid_bodies()[0].angular_velocity();
  EXPECT_GT(norm(w), 1.0);
  expect_restart_exact(dir, deck, 500);
  expect_result_files_resume(dir, deck, 1000);
}

const std::string kTriaxial = std::string(DEMFEM_SOURCE_DIR) + "/examples/triaxial/";

TEST_F(CheckpointFe, SpecimenPreparationResumesExactly) {
  // examples/triaxial/prep_small.k: 900 spheres generated in a rigid mould
  // (three rigid parts, three couplings) and grown toward a mean stress
  // (*DEMFEM_RADIUS_EXPANSION, checked every 10 steps): the checkpoint
  // falls between two checks, while the spheres grow.
  const std::string deck = slurp(kTriaxial + "prep_small.k");
  world::World probe(parse_deck(deck, "prep.k"));
  ASSERT_TRUE(probe.has_expansion());
  run(probe, 1205);
  EXPECT_TRUE(probe.expanding());
  EXPECT_GT(probe.surface_contacts(), 0);
  expect_restart_exact(dir, deck, 1205);
}

TEST_F(CheckpointFe, AHeldMeanStressResumesExactly) {
  // 120 spheres in a box of planar walls, no gravity, grown (RATE dt about
  // 1e-3) to a mean stress of 2 kPa over the box and held there: the
  // checkpoint falls in the held phase, where each check sets the growth
  // (or shrinkage) of the next ten steps from the stress's error.
  std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n1.0\n*CONTROL_DISCRETE_ELEMENT\n0.3,0.3,0.4,0.05\n"
      "*DEMFEM_DE_MODEL\n1,0.5\n*MAT_ELASTIC\n1,2650.0,5.0e7,0.25\n*PART\nsand\n1,0,1\n";
  for (const char* wall : {"0,0,0,0,0,1", "0,0,0,1,0,0", "0.012,0,0,-1,0,0", "0,0,0,0,1,0",
                           "0,0.012,0,0,-1,0", "0,0,0.012,0,0,-1"})
    deck += std::string("*RIGIDWALL_PLANAR\n0\n") + wall + ",0.3\n";
  deck +=
      "*DATABASE_GLSTAT\n0.001\n*DEMFEM_MEASURE_REGION\n1,1,0\n0,0,0,0.012,0.012,0.012\n"
      "*DEMFEM_GENERATE\n1,120,0.8e-3,1.0e-3,5,1\n*DEMFEM_RADIUS_EXPANSION\n1,2,2000.0,300.0\n*END\n";
  world::World probe(parse_deck(deck, "grow.k"));
  int steps = 0;
  while (probe.expansion_reached_time() < 0.0 && steps < 20000) {
    run(probe, 10);
    steps += 10;
  }
  ASSERT_GE(probe.expansion_reached_time(), 0.0) << "the stress was not reached in " << steps << " steps";
  const int half = steps + 505;  // between two checks of the held phase
  run(probe, half - steps);
  // Held, off its target: the next ten steps grow or shrink by the error.
  EXPECT_FALSE(probe.expanding());
  EXPECT_NE(probe.expansion_value(), 2000.0);
  expect_restart_exact(dir, deck, half);
}

TEST_F(CheckpointFe, TriaxialTestResumesExactly) {
  // examples/triaxial/tri_small_100.k on a specimen taken out of the
  // preparation early (1500 steps: loose, but touching the mould): the
  // membrane (subcycled), the cell pressure ramping up, the top platen on
  // its servo, the volume the membrane encloses, three couplings with
  // their histories.
  world::World prep(read_deck(kTriaxial + "prep_small.k"));
  run(prep, 1500);
  fs::create_directories(dir / "prep_small.out");
  write_specimen(prep, (dir / "prep_small.out" / "specimen.k").string());
  const std::string deck = slurp(kTriaxial + "tri_small_100.k");
  write("tri_small_100.k", deck);
  world::World probe(read_deck((dir / "tri_small_100.k").string()));
  ASSERT_EQ(probe.servos().size(), 1u);
  ASSERT_EQ(probe.volume_measures().size(), 1u);
  run(probe, 1003);
  EXPECT_GT(probe.fem()->membrane_substeps(), 1);
  EXPECT_NE(probe.servo_velocity(0), 0.0);
  EXPECT_GT(probe.surface_contacts(), 0);
  // expect_restart_exact writes the deck as deck.k beside the specimen's
  // folder, which its *INCLUDE names relative to the deck.
  expect_restart_exact(dir, deck, 1003);
}

}  // namespace
}  // namespace demfem::io
