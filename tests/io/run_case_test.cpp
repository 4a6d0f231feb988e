// Checks io/src/run_case.cpp with the writers it drives (glstat.cpp,
// summary.cpp, states_h5.cpp), and the `demfem` command end to end.
#include "demfem/io/run_case.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/io/deck.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

namespace fs = std::filesystem;
using namespace demfem::test;

// Three spheres on a floor under gravity: 100 steps of 1e-5 to 1e-3,
// glstat and states every 3e-4 (so the end, 1e-3, is an extra row).
const char* kDeck = R"(*KEYWORD
*CONTROL_TERMINATION
1.0e-3
*CONTROL_TIMESTEP
1.0e-5
*DATABASE_GLSTAT
3.0e-4
*DATABASE_BINARY_D3PLOT
3.0e-4
*MAT_ELASTIC
1,2500.0,1.0e7,0.3
*PART
grains
1,0,1
*NODE
11,0.0,0.0,1.0e-3
12,2.5e-3,0.0,1.5e-3
13,5.0e-3,0.0,1.0e-3
*ELEMENT_DISCRETE_SPHERE
11,1,0,0,1.0e-3
12,1,0,0,1.0e-3
13,1,0,0,1.5e-3
*INITIAL_VELOCITY_NODE
12,0.1,0.0,0.0
*LOAD_BODY_Z
0,9.81
*RIGIDWALL_PLANAR
0
0,0,0,0,0,1
*END
)";

using RunCase = TempDir;

TEST_F(RunCase, GlstatRowsAtIntervalAndEnd) {
  const Summary s = run_case(parse_deck(kDeck, "run.k"), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  const std::vector<std::string> lines = split(slurp(dir / "glstat.csv"), '\n');
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0].rfind("time,step,dt,particles,contacts,kinetic_energy,rotational_energy", 0), 0u)
      << lines[0];
  ASSERT_EQ(lines.size(), 6u) << "header + rows at 0, 3e-4, 6e-4, 9e-4 and the end 1e-3";
  const double times[] = {0.0, 3e-4, 6e-4, 9e-4, 1e-3};
  const long steps[] = {0, 30, 60, 90, 100};
  const size_t columns = split(lines[0], ',').size();
  for (size_t r = 0; r < 5; ++r) {
    const std::vector<std::string> f = split(lines[r + 1], ',');
    ASSERT_EQ(f.size(), columns) << lines[r + 1];
    EXPECT_NEAR(std::stod(f[0]), times[r], 1e-12) << lines[r + 1];
    EXPECT_EQ(std::stol(f[1]), steps[r]) << lines[r + 1];
    EXPECT_DOUBLE_EQ(std::stod(f[2]), 1e-5);
    EXPECT_EQ(std::stol(f[3]), 3);
    EXPECT_GE(std::stod(f[5]), 0.0);
  }
  // sphere 12 moves at 0.1 m/s at first: kinetic energy 1/2 m v^2 = 0.5 * 1.0471976e-5 * 0.01
  EXPECT_NEAR(std::stod(split(lines[1], ',')[5]), 5.235987756e-8, 1e-15);
  // The balance closes the row: with spheres only, the total is their
  // kinetic, rotational and elastic energy; what was given at the start is
  // the start's energy.
  const std::string balance =
      "total_energy,external_work,dissipated_energy,capillary_energy,surface_elastic_energy";
  ASSERT_EQ(lines[0].substr(lines[0].size() - balance.size()), balance) << lines[0];
  for (size_t r = 0; r < 5; ++r) {
    const std::vector<std::string> f = split(lines[r + 1], ',');
    const double total = std::stod(f[columns - 5]),
                 held = std::stod(f[5]) + std::stod(f[6]) + std::stod(f[7]);
    EXPECT_NEAR(total, held, 1e-9 * held) << lines[r + 1];  // as printed, 10 digits
    EXPECT_GE(std::stod(f[columns - 3]), -1e-3 * total) << "dissipated: " << lines[r + 1];
    if (r == 0) {
      EXPECT_EQ(std::stod(f[columns - 4]), 0.0);  // no external work yet
    }
  }
}

TEST_F(RunCase, SummaryJson) {
  const Summary s = run_case(parse_deck(kDeck, "run.k"), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.steps, 100);
  const std::string json = slurp(dir / "summary.json");
  EXPECT_EQ(json_value(json, "status"), "\"ok\"");
  EXPECT_NEAR(std::stod(json_value(json, "end_time")), 1e-3, 1e-12);
  EXPECT_EQ(json_value(json, "steps"), "100");
  EXPECT_NEAR(std::stod(json_value(json, "dt")), 1e-5, 1e-15);
  EXPECT_EQ(json_value(json, "particles"), "3");
  EXPECT_EQ(std::stol(json_value(json, "contacts")), s.contacts);
  // The build of the start at least, and no more than one a step.
  EXPECT_GE(std::stol(json_value(json, "neighbour_builds")), 1);
  EXPECT_LE(std::stol(json_value(json, "neighbour_builds")), 101);
  EXPECT_EQ(std::stol(json_value(json, "neighbour_builds")), s.neighbour_builds);
  EXPECT_GE(std::stod(json_value(json, "wall_seconds")), 0.0);
  EXPECT_GT(std::stod(json_value(json, "particle_steps_per_second")), 0.0);
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(json[json.find_last_not_of(" \n")], '}');
}

TEST_F(RunCase, StatesH5AndXdmf) {
  const Summary s = run_case(parse_deck(kDeck, "run.k"), {dir.string(), false, nullptr});
  ASSERT_EQ(s.status, "ok") << s.message;
  const std::string h5 = (dir / "states.h5").string();
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const double want_t[] = {0.0, 3e-4, 6e-4, 9e-4, 1e-3};
  for (int k = 0; k < 5; ++k) {
    char group[32];
    std::snprintf(group, sizeof group, "/states/%06d/", k);
    const std::string g = group;
    const std::vector<double> t = read_all<double>(file, g + "time", H5T_NATIVE_DOUBLE, 1);
    ASSERT_EQ(t.size(), 1u) << g;
    EXPECT_NEAR(t[0], want_t[k], 1e-12) << g;
    const Dataset id = shape(file, g + "id");
    EXPECT_EQ(id.rank, 1) << g;
    EXPECT_EQ(id.dims[0], 3u) << g;
    for (const char* vec : {"position", "velocity", "angular_velocity", "force"}) {
      const Dataset d = shape(file, g + vec);
      EXPECT_EQ(d.rank, 2) << g << vec;
      EXPECT_EQ(d.dims[0], 3u) << g << vec;
      EXPECT_EQ(d.dims[1], 3u) << g << vec;
    }
    const Dataset r = shape(file, g + "radius");
    EXPECT_EQ(r.rank, 1) << g;
    EXPECT_EQ(r.dims[0], 3u) << g;
  }
  EXPECT_LT(H5Lexists(file, "/states/000005", H5P_DEFAULT), 1) << "one state too many";
  // contents of the first state: ids, radii and positions of the deck
  std::vector<int64_t> ids = read_all<int64_t>(file, "/states/000000/id", H5T_NATIVE_INT64, 3);
  std::vector<double> radius = read_all<double>(file, "/states/000000/radius", H5T_NATIVE_DOUBLE, 3);
  std::vector<double> x = read_all<double>(file, "/states/000000/position", H5T_NATIVE_DOUBLE, 9);
  std::vector<double> v = read_all<double>(file, "/states/000000/velocity", H5T_NATIVE_DOUBLE, 9);
  H5Fclose(file);
  ASSERT_EQ(ids.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    if (ids[i] == 13) {
      EXPECT_DOUBLE_EQ(radius[i], 1.5e-3);
      EXPECT_DOUBLE_EQ(x[3 * i], 5e-3);
      EXPECT_DOUBLE_EQ(x[3 * i + 2], 1e-3);
    } else if (ids[i] == 12) {
      EXPECT_DOUBLE_EQ(radius[i], 1e-3);
      EXPECT_DOUBLE_EQ(v[3 * i], 0.1);
      EXPECT_DOUBLE_EQ(x[3 * i + 2], 1.5e-3);
    } else {
      EXPECT_EQ(ids[i], 11);
      EXPECT_DOUBLE_EQ(radius[i], 1e-3);
    }
  }
  const std::string xdmf = slurp(dir / "states.xdmf");
  EXPECT_TRUE(contains(xdmf, "<Xdmf")) << xdmf.substr(0, 200);
  EXPECT_TRUE(contains(xdmf, "states.h5:/states/000000/position"));
  EXPECT_TRUE(contains(xdmf, "states.h5:/states/000004/velocity"));
  EXPECT_FALSE(contains(xdmf, "/states/000005/"));
}

TEST_F(RunCase, ErrorDeckGivesStatusError) {
  std::string text = kDeck;
  // a domain that leaves node 13 outside: the simulation rejects it
  text.replace(text.find("*END"), 4, "*DEMFEM_DOMAIN\n-1,1,-1,1,0,4.0e-3,0,0,0\n*END");
  const std::string deck = write("err.k", text);
  text.replace(text.find("5.0e-3,0.0,1.0e-3"), 17, "5.0e-3,0.0,9.0e-3");
  const Summary s = run_case(parse_deck(text, deck), {dir.string(), false, nullptr});
  EXPECT_EQ(s.status, "error");
  EXPECT_TRUE(contains(s.message, "node 13")) << s.message;
  const std::string json = slurp(dir / "summary.json");
  EXPECT_EQ(json_value(json, "status"), "\"error\"");
  EXPECT_TRUE(contains(json_value(json, "message"), "node 13")) << json;
}

// A sphere between a floor and a ceiling with a time step 100 times too large.
const char* kBlowUpDeck = R"(*KEYWORD
*CONTROL_TERMINATION
1.0e+3
*CONTROL_TIMESTEP
1.0e-2
*MAT_ELASTIC
1,2500.0,1.0e7,0.3
*PART
grains
1,0,1
*NODE
77,0.0,0.0,0.9e-3
*ELEMENT_DISCRETE_SPHERE
77,1,0,0,1.0e-3
*RIGIDWALL_PLANAR
0
0,0,0,0,0,1
*RIGIDWALL_PLANAR
0
0,0,4.0e-3,0,0,0
*END
)";

TEST_F(RunCase, BlowUpEndsWithErrorNamingTheNode) {
  const Summary s = run_case(parse_deck(kBlowUpDeck, "blow.k"), {dir.string(), false, nullptr});
  EXPECT_EQ(s.status, "error");
  EXPECT_TRUE(contains(s.message, "node 77")) << s.message;
  // The guard stops it when the sphere's centre crosses the wall, before
  // its state turns non-finite.
  EXPECT_EQ(s.code, Status::NonFiniteState);
  EXPECT_TRUE(contains(s.message, "*RIGIDWALL_PLANAR")) << s.message;
  EXPECT_LT(s.end_time, 100.0);  // long before ENDTIM = 1000
  const std::string json = slurp(dir / "summary.json");
  EXPECT_EQ(json_value(json, "status"), "\"error\"");
  EXPECT_TRUE(contains(json_value(json, "message"), "node 77")) << json;
  // the first outputs were written, and the index to them
  EXPECT_GE(split(slurp(dir / "glstat.csv"), '\n').size(), 2u);
  EXPECT_TRUE(contains(slurp(dir / "states.xdmf"), "states.h5:/states/000000/position"));
}

// Eight spheres in a box of six walls with a time step 100 times too large:
// run_case must end with status "error", whatever the engine meets on the
// way to the non-finite state (at present the neighbour list throws
// std::length_error when the spheres are 2^31 cells apart).
TEST_F(RunCase, BlowUpInABoxNeverThrows) {
  std::string text = kBlowUpDeck;
  std::string nodes, spheres;
  int64_t id = 500;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c, ++id) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "%lld,%.6e,%.6e,%.6e\n", static_cast<long long>(id),
                      0.9e-3 + 4.2e-3 * a, 3e-3 + 4e-3 * b, 3e-3 + 4.1e-3 * c);
        nodes += buf;
        spheres += std::to_string(id) + ",1,0,0,1.0e-3\n";
      }
  text.replace(text.find("77,0.0,0.0,0.9e-3\n"), 18, nodes);
  text.replace(text.find("77,1,0,0,1.0e-3\n"), 16, spheres);
  const size_t walls = text.find("*RIGIDWALL_PLANAR");
  text.replace(walls, text.find("*END") - walls,
               "*RIGIDWALL_PLANAR\n0\n0,0,0,1,0,0\n*RIGIDWALL_PLANAR\n0\n0.01,0,0,0,0,0\n"
               "*RIGIDWALL_PLANAR\n0\n0,0,0,0,1,0\n*RIGIDWALL_PLANAR\n0\n0,0.01,0,0,0,0\n"
               "*RIGIDWALL_PLANAR\n0\n0,0,0,0,0,1\n*RIGIDWALL_PLANAR\n0\n0,0,0.01,0,0,0\n");
  const world::WorldModel deck = parse_deck(text, "box.k");
  ASSERT_EQ(deck.spheres.size(), 8u);
  ASSERT_EQ(deck.dem.walls.size(), 6u);
  Summary s;
  ASSERT_NO_THROW(s = run_case(deck, {dir.string(), false, nullptr}));
  EXPECT_EQ(s.status, "error") << s.message;
  EXPECT_FALSE(s.message.empty());
  EXPECT_EQ(json_value(slurp(dir / "summary.json"), "status"), "\"error\"");
}

TEST_F(RunCase, WarningsGoToTheLog) {
  std::string text = kDeck;
  text.replace(text.find("*END"), 4, "*CONTROL_ENERGY\n2\n*END");
  const std::string log_path = (dir / "log.txt").string();
  std::FILE* log = std::fopen(log_path.c_str(), "w");
  ASSERT_NE(log, nullptr);
  const Summary s = run_case(parse_deck(text, "warn.k"), {(dir / "out").string(), false, log});
  std::fclose(log);
  EXPECT_EQ(s.status, "ok") << s.message;
  EXPECT_TRUE(contains(slurp(log_path), "*CONTROL_ENERGY")) << slurp(log_path);
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
}

TEST(RunCaseNames, DefaultOutputDir) {
  EXPECT_EQ(default_output_dir("runs/box.k"), "runs/box.out");
  EXPECT_EQ(default_output_dir("box.key"), "box.out");
}

// --- the command ---------------------------------------------------------

int run_command(const std::string& args) {
  const std::string cmd = std::string("\"") + DEMFEM_BINARY + "\" " + args;
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

using Command = TempDir;

TEST_F(Command, RunsADeck) {
  const std::string deck = write("ok.k", kDeck);
  const fs::path out = dir / "results";
  const int rc = run_command("run \"" + deck + "\" -o \"" + out.string() + "\" > \"" +
                             (dir / "stdout").string() + "\" 2> \"" + (dir / "stderr").string() + "\"");
  EXPECT_EQ(rc, 0) << slurp(dir / "stderr");
  EXPECT_TRUE(fs::exists(out / "glstat.csv"));
  EXPECT_TRUE(fs::exists(out / "states.h5"));
  EXPECT_TRUE(fs::exists(out / "states.xdmf"));
  EXPECT_EQ(json_value(slurp(out / "summary.json"), "status"), "\"ok\"");
  EXPECT_TRUE(contains(slurp(dir / "stdout"), "100 steps")) << slurp(dir / "stdout");
}

TEST_F(Command, DefaultOutputDirectory) {
  const std::string deck = write("box.k", kDeck);
  const int rc = run_command("run \"" + deck + "\" > /dev/null 2> \"" + (dir / "stderr").string() + "\"");
  EXPECT_EQ(rc, 0) << slurp(dir / "stderr");
  EXPECT_TRUE(fs::exists(dir / "box.out" / "summary.json"));
}

TEST_F(Command, MalformedDeckFailsNamingFileAndLine) {
  std::string text = kDeck;
  text.replace(text.find("12,2.5e-3,0.0,1.5e-3"), 20, "12,2.5e-3,0.0,1.5.3");  // line 17
  const std::string deck = write("bad.k", text);
  const std::string err = (dir / "stderr").string();
  const int rc =
      run_command("run \"" + deck + "\" -o \"" + (dir / "o").string() + "\" > /dev/null 2> \"" + err + "\"");
  EXPECT_NE(rc, 0);
  const std::string msg = slurp(err);
  EXPECT_TRUE(contains(msg, deck + ":17")) << msg;
  EXPECT_TRUE(contains(msg, "*NODE")) << msg;
  EXPECT_TRUE(contains(msg, "field Z")) << msg;
}

TEST_F(Command, MissingFileFails) {
  const std::string missing = (dir / "no_such.k").string();
  const std::string err = (dir / "stderr").string();
  const int rc = run_command("run \"" + missing + "\" -o \"" + (dir / "o").string() + "\" > /dev/null 2> \"" +
                             err + "\"");
  EXPECT_NE(rc, 0);
  EXPECT_TRUE(contains(slurp(err), missing)) << slurp(err);
  EXPECT_FALSE(fs::exists(dir / "o" / "summary.json"));
}

TEST_F(Command, UsageErrors) {
  EXPECT_NE(run_command("> /dev/null 2>&1"), 0);
  EXPECT_NE(run_command("frobnicate x.k > /dev/null 2>&1"), 0);
  EXPECT_EQ(run_command("--version > /dev/null 2>&1"), 0);
}

}  // namespace
}  // namespace demfem::io
