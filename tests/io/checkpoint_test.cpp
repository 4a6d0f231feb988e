// Checks io/src/checkpoint.cpp and the state lists it writes
// (Simulation::archive, World::archive): a run of 2N steps and a run of N
// steps, a checkpoint, a World built anew from the same deck, the
// checkpoint read into it and N more steps end in the same bits; a
// truncated file, a flipped byte in a dataset, another format version and
// another model's checkpoint are refused naming the file, and change
// nothing. The FE structures', couplings' and host surfaces' state:
// checkpoint_fe_test.cpp.
#include "demfem/io/checkpoint.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "checkpoint_support.hpp"
#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "demfem/world/world.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;
using Checkpoint = TempDir;

// 80 Hertzian spheres with sliding, rolling and twisting friction poured
// into a box of planar walls under a strong gravity (100 m/s^2: they land
// within the test's few thousand steps): every kind of pair and wall
// history is live when the checkpoint is taken.
std::string pour_deck(const std::string& endtim = "1.0", int spheres = 80) {
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + endtim +
         "\n*CONTROL_DISCRETE_ELEMENT\n0.3,0.3,0.4,0.05\n"
         "*DEMFEM_DE_MODEL\n1,0.5,0.1\n"
         "*MAT_ELASTIC\n1,2650.0,5.0e7,0.25\n*PART\nsand\n1,0,1\n"
         "*LOAD_BODY_Z\n0,100.0\n"
         "*RIGIDWALL_PLANAR\n0\n0,0,0,0,0,1,0.3\n"
         "*RIGIDWALL_PLANAR\n0\n0,0,0,1,0,0,0.3\n*RIGIDWALL_PLANAR\n0\n0.012,0,0,-1,0,0,0.3\n"
         "*RIGIDWALL_PLANAR\n0\n0,0,0,0,1,0,0.3\n*RIGIDWALL_PLANAR\n0\n0,0.012,0,0,-1,0,0.3\n"
         "*DATABASE_GLSTAT\n0.001\n"
         "*DEMFEM_MEASURE_REGION\n1,1,0\n0.0005,0.0005,0.0005,0.0115,0.0115,0.008\n"
         "*DEMFEM_GENERATE\n1," +
         std::to_string(spheres) + ",0.8e-3,1.0e-3,7,1\n*END\n";
}

// The deck ending at `endtim` (ENDTIM on the card after *CONTROL_TERMINATION).
std::string ending_at(std::string deck, const std::string& endtim) {
  const std::string key = "*CONTROL_TERMINATION\n";
  const size_t a = deck.find(key) + key.size();
  return deck.replace(a, deck.find('\n', a) - a, endtim);
}

world::World pour(const fs::path& dir) {
  return world::World(parse_deck(pour_deck(), (dir / "pour.k").string()));
}

constexpr int kHalf = 3000;

TEST_F(Checkpoint, RestartedRunEndsInTheSameBitsAsTheWholeRun) {
  world::World whole = pour(dir);
  run(whole, 2 * kHalf);
  ASSERT_GT(whole.dem().contacts(), 50);  // friction, rolling and twisting springs are live

  world::World first = pour(dir);
  run(first, kHalf);
  ASSERT_GT(first.dem().contacts(), 20);  // live histories in the checkpoint
  const std::string file = (dir / "0000003000.h5").string();
  write_checkpoint(file, first);
  EXPECT_FALSE(fs::exists(file + ".tmp"));

  world::World resumed = pour(dir);  // the model from the deck, the state from the file
  read_checkpoint(file, resumed);
  expect_same_state(first, resumed);
  EXPECT_EQ(resumed.steps(), kHalf);
  run(resumed, kHalf);
  expect_same_state(whole, resumed);
  EXPECT_EQ(resumed.time(), whole.time());
  const world::EnergyBalance e1 = whole.energy_balance(), e2 = resumed.energy_balance();
  EXPECT_EQ(e1.total(), e2.total());
  EXPECT_EQ(e1.external, e2.external);
}

std::string refusal(const std::string& file, world::World& w) {
  try {
    read_checkpoint(file, w);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(Checkpoint, DamagedOrForeignFilesAreRefusedAndChangeNothing) {
  world::World w = pour(dir);
  run(w, 200);
  const std::string good = (dir / "good.h5").string();
  write_checkpoint(good, w);
  world::World fresh = pour(dir);
  const Bytes before = bytes_of(fresh);
  auto unchanged = [&] {
    const Bytes after = bytes_of(fresh);
    for (size_t k = 0; k < after.fields.size(); ++k)
      EXPECT_TRUE(after.fields[k].second == before.fields[k].second) << after.fields[k].first << " changed";
  };
  const std::vector<char> content = [&] {
    std::ifstream in(good, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), {});
  }();
  auto write_copy = [&](const std::string& name, const std::vector<char>& c) {
    const std::string p = (dir / name).string();
    std::ofstream(p, std::ios::binary).write(c.data(), static_cast<std::streamsize>(c.size()));
    return p;
  };

  // Truncated to half.
  const std::string truncated =
      write_copy("truncated.h5", {content.begin(), content.begin() + content.size() / 2});
  std::string msg = refusal(truncated, fresh);
  EXPECT_TRUE(contains(msg, "checkpoint " + truncated)) << msg;
  EXPECT_TRUE(contains(msg, "damaged") || contains(msg, "truncated")) << msg;
  unchanged();

  // One byte flipped inside the positions' data (found in the file by the
  // bytes of the first sphere's position): the Fletcher-32 checksum fails.
  std::vector<char> flipped = content;
  {
    const Vec3 x0 = w.dem().particles().x[0];
    const char* key = reinterpret_cast<const char*>(&x0);
    const auto at = std::search(flipped.begin(), flipped.end(), key, key + sizeof(Vec3));
    ASSERT_NE(at, flipped.end());
    at[sizeof(Vec3) + 3] ^= 0x10;  // in the second sphere's position
  }
  const std::string bad_byte = write_copy("flipped.h5", flipped);
  msg = refusal(bad_byte, fresh);
  EXPECT_TRUE(contains(msg, "dem/particles/x")) << msg;
  EXPECT_TRUE(contains(msg, "checksum")) << msg;
  unchanged();

  // Another format version.
  const std::string other = write_copy("other_version.h5", content);
  {
    const hid_t f = H5Fopen(other.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
    const int64_t v = kCheckpointFormatVersion + 1;
    H5Awrite(a, H5T_NATIVE_INT64, &v);
    H5Aclose(a);
    H5Fclose(f);
  }
  msg = refusal(other, fresh);
  EXPECT_TRUE(contains(msg, "of another format")) << msg;
  EXPECT_TRUE(contains(msg, "checkpoint format " + std::to_string(kCheckpointFormatVersion + 1))) << msg;
  EXPECT_TRUE(contains(msg, "(format " + std::to_string(kCheckpointFormatVersion) + ")")) << msg;
  unchanged();

  // Another model's state layout (a second measurement region, a clock more).
  std::string deck = pour_deck();
  deck.insert(deck.find("*END"), "*DEMFEM_MEASURE_REGION\n2,1,0\n0,0,0,0.01,0.01,0.01\n");
  world::World two(parse_deck(deck, (dir / "two.k").string()));
  msg = refusal(good, two);
  EXPECT_TRUE(contains(msg, "another state layout")) << msg;

  // Not a file, not HDF5.
  EXPECT_TRUE(contains(refusal((dir / "none.h5").string(), fresh), "no such file"));
  const std::string text = write_copy("text.h5", {'h', 'e', 'l', 'l', 'o'});
  EXPECT_TRUE(contains(refusal(text, fresh), "not an HDF5 file")) << refusal(text, fresh);
  unchanged();
}

TEST_F(Checkpoint, ASourceAndASinkResumeExactly) {
  // A source throwing spheres up from z = 12 mm over the whole run (its
  // random stream drawn on after the checkpoint) and a sink, the active
  // region ending at 12.5 mm: the thrown spheres leave it and are removed.
  std::string deck = pour_deck("1.0", 30);
  deck.insert(
      deck.find("*END"),
      "*DEFINE_DE_INJECTION\n1,0,0.006,0.006,0.012,0.008,0.008,0\n"
      "0.05,0.0008,0.001,0,0,0.5,0.0\n0,11\n"
      "*DEFINE_BOX\n5,-0.001,0.013,-0.001,0.013,-0.001,0.0125\n*DEFINE_DE_ACTIVE_REGION\n5,1,0,0,0\n");
  world::World probe(parse_deck(deck, "p.k"));
  run(probe, 3000);
  const int64_t injected = probe.dem().injected(), removed = probe.dem().removed();
  run(probe, 3000);
  // Spheres poured and removed before and after the checkpoint's step.
  ASSERT_GT(injected, 0);
  ASSERT_GT(removed, 0);
  ASSERT_GT(probe.dem().injected(), injected);
  ASSERT_GT(probe.dem().removed(), removed);
  expect_restart_exact(dir, deck, 3000);
  expect_result_files_resume(dir, ending_at(deck, "0.02"), 3000);
}

TEST_F(Checkpoint, BondsBreakingAcrossTheCheckpointResumeExactly) {
  // The poured spheres bonded to their neighbours within a gap of 0.3 mm
  // (113 weak bonds): 12 break in the first 1300 steps, 20 by 2600, as the
  // clusters land: before and after the checkpoint.
  std::string deck = pour_deck();
  deck.insert(deck.find("*END"), "*DEFINE_DE_BOND\n1,3,1,0\n1e7,0.5,2e4,2e4,0.8,0.1,-1,-0.3e-3\n");
  world::World probe(parse_deck(deck, "b.k"));
  const int64_t formed = probe.dem().bonds().stats().intact;
  ASSERT_GT(formed, 20);
  run(probe, 1500);
  const int64_t broken_half = probe.dem().bonds().stats().broken;
  run(probe, 1500);
  ASSERT_GT(broken_half, 0);
  ASSERT_GT(probe.dem().bonds().stats().broken, broken_half);  // breaks after the checkpoint's step too
  expect_restart_exact(dir, deck, 1500);
  expect_result_files_resume(dir, ending_at(deck, "0.01"), 1500);
}

TEST_F(Checkpoint, CapillaryBridgesResumeExactly) {
  // Wet spheres (CAP = 1: water's surface tension, bridges of 5 % of a tenth
  // of the two volumes): bridges form and break around the landing.
  std::string deck = pour_deck();
  const std::string dry = "*CONTROL_DISCRETE_ELEMENT\n0.3,0.3,0.4,0.05\n";
  deck.replace(deck.find(dry), dry.size(),
               "*CONTROL_DISCRETE_ELEMENT\n0.3,0.3,0.4,0.05,,,1\n0.072,0.05,0.0\n");
  world::World probe(parse_deck(deck, "wet.k"));
  run(probe, 3000);
  ASSERT_GT(probe.dem().bridges(), 0);  // bridges between separated spheres at the checkpoint's step
  expect_restart_exact(dir, deck, 3000);
  expect_result_files_resume(dir, ending_at(deck, "0.02"), 3000);
}

TEST_F(Checkpoint, TheDeckTravelsWithTheCheckpointIncludesAndAll) {
  // The walls in a file of their own, *INCLUDEd; the files removed after the
  // checkpoint: the model comes from the checkpoint.
  std::string deck = pour_deck();
  const size_t w0 = deck.find("*RIGIDWALL_PLANAR"), w1 = deck.find("*DATABASE_GLSTAT");
  write("walls.k", "*KEYWORD\n" + deck.substr(w0, w1 - w0) + "*END\n");
  deck.replace(w0, w1 - w0, "*INCLUDE\nwalls.k\n");
  const std::string main = write("pour.k", deck);
  world::World whole(read_deck(main));
  run(whole, 2 * kHalf);
  world::World first(read_deck(main));
  ASSERT_EQ(first.deck_sources().size(), 2u);
  run(first, kHalf);
  const std::string file = (dir / "c.h5").string();
  write_checkpoint(file, first);
  fs::remove(dir / "walls.k");
  fs::remove(dir / "pour.k");
  const std::vector<world::DeckSource> sources = read_checkpoint_deck(file);
  ASSERT_EQ(sources.size(), 2u);
  EXPECT_EQ(sources[0].path, main);
  world::World resumed(parse_deck_sources(sources));
  read_checkpoint(file, resumed);
  run(resumed, kHalf);
  expect_same_state(whole, resumed);
  EXPECT_TRUE(sources[1].text.find("RIGIDWALL_PLANAR") != std::string::npos);  // the included file, as read

  // A model built by calls has no deck to keep: its checkpoint's state is
  // read into a World its host builds again.
  world::WorldModel by_calls = parse_deck(pour_deck(), "p.k");
  by_calls.sources.clear();
  world::World w(std::move(by_calls));
  write_checkpoint((dir / "calls.h5").string(), w);
  try {
    read_checkpoint_deck((dir / "calls.h5").string());
    ADD_FAILURE() << "a deck was read from a checkpoint without one";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "holds no deck")) << e.what();
  }
}

// --- the run's checkpoints: *DATABASE_BINARY_RUNRSF, demfem run --checkpoint-every ---

TEST(CheckpointDeck, DatabaseBinaryRunrsf) {
  auto with_runrsf = [](const std::string& card) {
    std::string d = pour_deck();
    d.insert(d.find("*END"), "*DATABASE_BINARY_RUNRSF\n" + card + "\n");
    return d;
  };
  const world::WorldModel m = parse_deck(with_runrsf("500,3"), "r.k");
  EXPECT_EQ(m.output.checkpoint_every, 500);
  EXPECT_EQ(m.output.checkpoint_keep, 3);
  EXPECT_EQ(parse_deck(with_runrsf("500"), "r.k").output.checkpoint_keep, 1);  // NR blank: 1
  EXPECT_EQ(parse_deck(pour_deck(), "r.k").output.checkpoint_every, 0);        // none
  for (const auto& [card, says] :
       {std::pair{"0,2", "field CYCL must be a positive number of steps"},
        std::pair{"100,-1", "field NR must be at least 1"},
        std::pair{"100,1,1", "field BEAM is not supported"}, std::pair{"-5", "field CYCL"}}) {
    try {
      parse_deck(with_runrsf(card), "r.k");
      ADD_FAILURE() << card << " was read";
    } catch (const Error& e) {
      EXPECT_TRUE(contains(e.what(), "r.k")) << e.what();
      EXPECT_TRUE(contains(e.what(), "DATABASE_BINARY_RUNRSF")) << e.what();
      EXPECT_TRUE(contains(e.what(), says)) << e.what();
    }
  }
}

TEST_F(Checkpoint, RunWritesNumberedCheckpointsAndKeepsTheLastOnes) {
  std::string deck = pour_deck("0.0099");  // about 2500 steps
  deck.insert(deck.find("*END"), "*DATABASE_BINARY_RUNRSF\n1000,1\n");
  RunOptions opt;
  opt.out_dir = (dir / "run.out").string();
  const Summary s = run_case(parse_deck(deck, (dir / "pour.k").string()), opt);
  ASSERT_EQ(s.status, "ok") << s.message;
  ASSERT_GT(s.steps, 2000);
  const fs::path cp = dir / "run.out" / "checkpoints";
  EXPECT_FALSE(fs::exists(cp / "0000001000.h5"));  // NR = 1: the older one went
  EXPECT_TRUE(fs::exists(cp / "0000002000.h5"));
  EXPECT_EQ(s.checkpoint, "checkpoints/0000002000.h5");
  // --checkpoint-every and --keep (the options) win over the deck's card.
  opt.out_dir = (dir / "opt.out").string();
  opt.checkpoint_every = 500;
  opt.checkpoint_keep = 5;
  ASSERT_EQ(run_case(parse_deck(deck, (dir / "pour.k").string()), opt).status, "ok");
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "opt.out" / "checkpoints")) files += e.is_regular_file();
  EXPECT_EQ(files, 5u);  // 500 ... 2500
  EXPECT_TRUE(fs::exists(dir / "opt.out" / "checkpoints" / "0000000500.h5"));

  // The run's checkpoint is the state the world had at that step.
  world::World at = pour(dir);
  run(at, 2000);
  world::World read = pour(dir);
  read_checkpoint((cp / "0000002000.h5").string(), read);
  expect_same_state(at, read, true);
}

// --- demfem restart: the run goes on, its result files with it ---

// The datasets of a state of states.h5, as bytes.
std::vector<double> state_positions(const fs::path& h5, const std::string& state) {
  const hid_t f = H5Fopen(h5.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::vector<double> x;
  const std::string name = "states/" + state + "/position";
  if (f >= 0 && H5Lexists(f, "states", H5P_DEFAULT) > 0 &&
      H5Lexists(f, ("states/" + state).c_str(), H5P_DEFAULT) > 0) {
    const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    const hid_t sp = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(sp, dims, nullptr);
    x.resize(static_cast<size_t>(dims[0] * 3));
    if (!x.empty()) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
    H5Sclose(sp);
    H5Dclose(d);
  }
  if (f >= 0) H5Fclose(f);
  return x;
}

TEST_F(Checkpoint, RestartedFromAnEarlierCheckpointTheResultFilesAreTheWholeRunsByteForByte) {
  // The whole run, a checkpoint every 1000 steps, all kept: what a run
  // killed after step 1000 would have left, and more (the rows and states
  // written after the checkpoint, which the restart must drop and write
  // again).
  std::string deck = pour_deck("0.0099");
  deck.insert(deck.find("*END"), "*DATABASE_BINARY_D3PLOT\n0.002\n*DATABASE_BINARY_RUNRSF\n1000,10\n");
  const std::string main = write("pour.k", deck);
  RunOptions opt;
  opt.out_dir = (dir / "whole.out").string();
  ASSERT_EQ(run_case(read_deck(main), opt).status, "ok");
  fs::copy(dir / "whole.out", dir / "resumed.out", fs::copy_options::recursive);
  fs::remove(dir / "pour.k");  // the checkpoint holds the deck

  const std::string cp = (dir / "resumed.out" / "checkpoints" / "0000001000.h5").string();
  EXPECT_EQ(restart_output_dir(cp), (dir / "resumed.out").string());
  RunOptions again;
  again.out_dir = restart_output_dir(cp);
  const Summary s = restart_case(cp, again);
  ASSERT_EQ(s.status, "ok") << s.message;
  for (const char* f : {"glstat.csv", "measure_1.csv", "states.xdmf"})
    EXPECT_EQ(slurp(dir / "resumed.out" / f), slurp(dir / "whole.out" / f)) << f;
  for (const char* state : {"000000", "000002", "000005"})
    EXPECT_EQ(state_positions(dir / "resumed.out" / "states.h5", state),
              state_positions(dir / "whole.out" / "states.h5", state))
        << state;
  // --end-time goes on past the deck's: one more state, the rows after it.
  RunOptions longer;
  longer.out_dir = (dir / "longer.out").string();
  fs::copy(dir / "whole.out", dir / "longer.out", fs::copy_options::recursive);
  const Summary l =
      restart_case((dir / "longer.out" / "checkpoints" / "0000002000.h5").string(), longer, 0.012);
  ASSERT_EQ(l.status, "ok") << l.message;
  EXPECT_NEAR(l.end_time, 0.012, 1e-5);
  // A damaged checkpoint: an error summary naming it, nothing run.
  const Summary bad = restart_case((dir / "none.h5").string(), again);
  EXPECT_EQ(bad.status, "error");
  EXPECT_TRUE(contains(bad.message, "none.h5")) << bad.message;
}

// SIGTERM to the demfem command mid-run: it finishes its step, writes a
// checkpoint, exits with status 3 naming it; demfem restart ends the run in
// the result files of the run that was not stopped, byte for byte.
TEST_F(Checkpoint, SigtermStopsWithACheckpointThatResumesToTheUninterruptedRun) {
  std::string deck = pour_deck("0.4");  // about 100 000 steps: a second or more
  deck.insert(deck.find("*END"), "*DATABASE_BINARY_D3PLOT\n0.05\n");
  const std::string main = write("pour.k", deck);
  const std::string bin = DEMFEM_BINARY;
  ASSERT_EQ(
      std::system((bin + " run " + main + " -q -o " + (dir / "whole").string() + " > /dev/null").c_str()), 0);
  const std::string stopped = (dir / "stopped").string();
  const int rc = std::system(("timeout --preserve-status -s TERM 0.3 " + bin + " run " + main + " -q -o " +
                              stopped + " > /dev/null 2> " + (dir / "stopped.log").string())
                                 .c_str());
  ASSERT_TRUE(WIFEXITED(rc)) << rc;
  ASSERT_EQ(WEXITSTATUS(rc), 3) << "the run ended before the signal? " << slurp(dir / "stopped.log");
  const std::string log = slurp(dir / "stopped.log");
  EXPECT_TRUE(contains(log, "stopped on request at step")) << log;
  EXPECT_TRUE(contains(log, "checkpoints/")) << log;
  std::string checkpoint;
  for (const auto& e : fs::directory_iterator(fs::path(stopped) / "checkpoints"))
    checkpoint = e.path().string();
  ASSERT_FALSE(checkpoint.empty());
  EXPECT_TRUE(contains(log, checkpoint)) << log;
  ASSERT_EQ(std::system((bin + " restart " + checkpoint + " -q > /dev/null").c_str()), 0);
  for (const char* f : {"glstat.csv", "measure_1.csv", "states.xdmf"})
    EXPECT_EQ(slurp(fs::path(stopped) / f), slurp(dir / "whole" / f)) << f;
}

// SIGKILL at an instant the run is most likely writing a checkpoint (one
// every step, so writing is most of its time): whatever it was doing, every
// checkpoint left under its name reads back and resumes; only a temporary
// file may be cut short.
TEST_F(Checkpoint, AKillWhileWritingLeavesEveryCheckpointWhole) {
  const std::string main = write("pour.k", pour_deck("0.4"));
  const std::string bin = DEMFEM_BINARY;
  int cut_short = 0;  // kills that landed inside a write (a .tmp left)
  for (int k = 0; k < 3; ++k) {
    const fs::path out = dir / ("killed" + std::to_string(k));
    const std::string cmd = "timeout -s KILL " + std::to_string(1.0 + 0.3 * k) + " " + bin + " run " + main +
                            " -q --checkpoint-every 1 --keep 2 -o " + out.string() + " > /dev/null 2>&1";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 137) << "not killed: " << rc;
    int whole = 0;
    ASSERT_TRUE(fs::is_directory(out / "checkpoints")) << "killed before its first checkpoint";
    for (const auto& e : fs::directory_iterator(out / "checkpoints")) {
      if (e.path().extension() != ".h5") {  // the .tmp being written
        ++cut_short;
        continue;
      }
      world::World w(parse_deck_sources(read_checkpoint_deck(e.path().string())));
      EXPECT_NO_THROW(read_checkpoint(e.path().string(), w)) << e.path();
      run(w, 10);
      ++whole;
    }
    EXPECT_GE(whole, 1) << out;
  }
  // Writing (with its fsync) takes most of each step here: the kills land
  // in it (measured: every one of five).
  EXPECT_GE(cut_short, 1);
}

}  // namespace
}  // namespace demfem::io
