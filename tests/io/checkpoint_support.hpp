#pragma once
// What the checkpoint tests share: steps, the state list as bytes, and the
// restart check (2N steps against N, a checkpoint, a World from the
// checkpoint's deck, N more).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "demfem/io/checkpoint.hpp"
#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "demfem/world/world.hpp"
#include "support/io_support.hpp"

namespace demfem::test {

inline void run(world::World& w, int steps) {
  for (int k = 0; k < steps; ++k) ASSERT_EQ(w.step(w.energy_due_next()), Status::Ok) << w.last_error();
}

// Every field of the state list, as bytes, by name.
struct Bytes {
  std::vector<std::pair<std::string, std::vector<unsigned char>>> fields;
  template <class T>
  void operator()(const char* name, T& v) {
    std::vector<unsigned char> b;
    if constexpr (requires { v.data(); }) {
      b.resize(v.size() * sizeof(*v.data()));
      if (!b.empty()) std::memcpy(b.data(), static_cast<const void*>(v.data()), b.size());
    } else {
      b.resize(sizeof(T));
      std::memcpy(b.data(), static_cast<const void*>(&v), sizeof(T));
    }
    fields.emplace_back(name, std::move(b));
  }
};
inline Bytes bytes_of(world::World& w) {
  Bytes b;
  w.archive(b);
  return b;
}

// Every field the same; with `physics_only`, the output clocks and the
// forces recorded for the measurements left out (a world stepped without
// writing its outputs keeps them due).
inline void expect_same_state(world::World& a, world::World& b, bool physics_only = false) {
  const Bytes x = bytes_of(a), y = bytes_of(b);
  ASSERT_EQ(x.fields.size(), y.fields.size());
  for (size_t k = 0; k < x.fields.size(); ++k) {
    const std::string& name = x.fields[k].first;
    EXPECT_EQ(name, y.fields[k].first);
    if (physics_only && (name.rfind("clocks/", 0) == 0 || name.rfind("dem/record", 0) == 0)) continue;
    EXPECT_TRUE(x.fields[k].second == y.fields[k].second) << name << " differs";
  }
}

// 2N steps, and N + checkpoint + a World from the checkpoint's deck + N.
inline void expect_restart_exact(const std::filesystem::path& dir, const std::string& deck, int half) {
  const std::string main = (dir / "deck.k").string();
  std::ofstream(main) << deck;
  world::World whole(io::read_deck(main));
  run(whole, 2 * half);
  world::World first(io::read_deck(main));
  run(first, half);
  const std::string file = (dir / "half.h5").string();
  io::write_checkpoint(file, first);
  world::World resumed(io::parse_deck_sources(io::read_checkpoint_deck(file)));
  io::read_checkpoint(file, resumed);
  run(resumed, half);
  expect_same_state(whole, resumed);
}

// The same through `demfem run` and `demfem restart`: the whole run with a
// checkpoint every `every` steps (all kept), then a restart from the first
// into a copy of its output: the result files end the same, byte for byte
// (the rows written after the checkpoint dropped and written again).
inline void expect_result_files_resume(const std::filesystem::path& dir, std::string deck, int every) {
  namespace fs = std::filesystem;
  deck.insert(deck.find("*END"), "*DATABASE_BINARY_RUNRSF\n" + std::to_string(every) + ",100\n");
  const std::string main = (dir / "files.k").string();
  std::ofstream(main) << deck;
  io::RunOptions opt;
  opt.out_dir = (dir / "whole.out").string();
  const io::Summary s = io::run_case(io::read_deck(main), opt);
  ASSERT_EQ(s.status, "ok") << s.message;
  ASSERT_GT(s.steps, every) << "the run must go on past its first checkpoint";
  fs::copy(dir / "whole.out", dir / "resumed.out", fs::copy_options::recursive);
  char name[32];
  std::snprintf(name, sizeof name, "%010d.h5", every);
  const std::string cp = (dir / "resumed.out" / "checkpoints" / name).string();
  io::RunOptions again;
  again.out_dir = io::restart_output_dir(cp);
  const io::Summary r = io::restart_case(cp, again);
  ASSERT_EQ(r.status, "ok") << r.message;
  EXPECT_EQ(r.steps, s.steps);
  for (const char* f : {"glstat.csv", "rcforc.csv", "rbforc.csv"}) {
    if (!fs::exists(dir / "whole.out" / f)) continue;
    const std::string whole = slurp(dir / "whole.out" / f);
    EXPECT_GT(std::count(whole.begin(), whole.end(), '\n'), 2) << f;
    EXPECT_EQ(slurp(dir / "resumed.out" / f), whole) << f;
  }
}

}  // namespace demfem::test
