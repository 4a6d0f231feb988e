// Checks *INCLUDE (io/src/keyword_reader.cpp): the included keywords are
// read in its place, names relative to the including file, nested; *END
// ends its own file; errors inside an included file name that file and its
// line; a missing file, a loop and too deep a nesting are refused naming
// the *INCLUDE.
#include <gtest/gtest.h>

#include <string>

#include "demfem/io/deck.hpp"
#include "demfem/io/keyword_reader.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;
using Include = TempDir;

const char* kHead =
    "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-3\n*MAT_ELASTIC\n1,2500.0,1.0e7,0.3\n*PART\ngrains\n1,0,1\n";

std::string error_reading(const std::string& path) {
  try {
    read_deck(path);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error reading " << path;
  return {};
}

TEST_F(Include, NestedFilesAreReadInPlaceRelativeToTheirIncluder) {
  fs::create_directories(dir / "specimen");
  write("specimen/spheres.k",
        "$ the prepared specimen\n*NODE\n1,0,0,0\n2,0.01,0,0\n*INCLUDE\nmore.k\n"
        "*ELEMENT_DISCRETE_SPHERE\n1,1,0,0,0.001\n2,1,0,0,0.001\n*END\n*NODE\n99,9,9,9\n");
  write("specimen/more.k", "*NODE\n3,0.02,0,0\n*ELEMENT_DISCRETE_SPHERE\n3,1,0,0,0.002\n");
  const std::string main = write("main.k", std::string(kHead) + "*INCLUDE\nspecimen/spheres.k\n" +
                                               "*INITIAL_VELOCITY_NODE\n3,0.5,0,0\n*END\n");
  const world::WorldModel m = read_deck(main);
  ASSERT_EQ(m.spheres.size(), 3u);  // node 99 came after the included file's *END
  size_t k = 0;
  while (k < 3 && m.spheres.id[k] != 3) ++k;
  ASSERT_LT(k, 3u);
  EXPECT_DOUBLE_EQ(m.spheres.radius[k], 0.002);
  EXPECT_DOUBLE_EQ(m.spheres.v[k].x, 0.5);  // the main deck goes on after the *INCLUDE
  EXPECT_TRUE(m.warnings.empty());
}

TEST_F(Include, ErrorsInsideAnIncludedFileNameItAndItsLine) {
  fs::create_directories(dir / "specimen");
  write("specimen/spheres.k", "*NODE\n1,0,0,0\n*ELEMENT_DISCRETE_SPHERE\n1,1,0,0,-0.001\n");
  const std::string main = write("main.k", std::string(kHead) + "*INCLUDE\nspecimen/spheres.k\n*END\n");
  const std::string e = error_reading(main);
  EXPECT_TRUE(contains(e, (dir / "specimen" / "spheres.k").string() + ":4: *ELEMENT_DISCRETE_SPHERE: ")) << e;
  EXPECT_TRUE(contains(e, "field RADIUS of node 1 must be positive")) << e;
  // A node defined in the deck and again in the included file.
  write("specimen/spheres.k", "*NODE\n1,0,0,0\n");
  write("main.k", std::string(kHead) + "*NODE\n1,0,0,0\n*INCLUDE\nspecimen/spheres.k\n*END\n");
  EXPECT_TRUE(contains(error_reading(main), "node 1 is defined twice"));
}

TEST_F(Include, AMissingFileIsRefusedNamingTheInclude) {
  const std::string main = write("main.k", std::string(kHead) + "*INCLUDE\nnot_there.k\n*END\n");
  const std::string e = error_reading(main);
  EXPECT_TRUE(contains(e, main + ":10: *INCLUDE: cannot open 'not_there.k'")) << e;
  EXPECT_TRUE(contains(e, (dir / "not_there.k").string())) << e;
}

TEST_F(Include, OnlyRegularFilesAreRead) {
  const std::string main = write("main.k", std::string(kHead) + "*INCLUDE\n/dev/stdin\n*END\n");
  EXPECT_TRUE(contains(error_reading(main), "'/dev/stdin' is not a regular file"));
  write("main.k", std::string(kHead) + "*INCLUDE\n/proc/kmsg\n*END\n");  // a regular file that blocks
  EXPECT_TRUE(contains(error_reading(main), "'/proc/kmsg' is not a regular file"));
  fs::create_directories(dir / "adir");
  write("main.k", std::string(kHead) + "*INCLUDE\nadir\n*END\n");
  EXPECT_TRUE(contains(error_reading(main), "'adir' is not a regular file"));
}

TEST_F(Include, AFileThatIncludesItselfIsRefused) {
  write("a.k", "*INCLUDE\nb.k\n");
  write("b.k", "*NODE\n1,0,0,0\n*INCLUDE\na.k\n");
  const std::string main = write("main.k", std::string(kHead) + "*INCLUDE\na.k\n*END\n");
  const std::string e = error_reading(main);
  EXPECT_TRUE(contains(e, (dir / "b.k").string() + ":4: *INCLUDE: 'a.k' includes itself")) << e;
  // Directly.
  write("main.k", std::string(kHead) + "*INCLUDE\nmain.k\n*END\n");
  EXPECT_TRUE(contains(error_reading(main), "'main.k' includes itself"));
}

TEST_F(Include, NestingDeeperThanTheLimitIsRefused) {
  // (The names by +=: GCC 12 warns falsely, -Wrestrict, on "f" + to_string(k) here.)
  auto name = [](int k) {
    std::string s = "f";
    s += std::to_string(k);
    s += ".k";
    return s;
  };
  for (int k = 0; k < kMaxIncludeDepth + 2; ++k) write(name(k), "*INCLUDE\n" + name(k + 1) + "\n");
  const std::string main = write("main.k", std::string(kHead) + "*INCLUDE\nf0.k\n*END\n");
  EXPECT_TRUE(contains(error_reading(main), "includes nest deeper than 16 files"));
}

TEST_F(Include, VariantsThatWouldBeMisreadAreRefused) {
  const std::string main =
      write("main.k", std::string(kHead) + "*INCLUDE_TRANSFORM\nspecimen.k\n0,0,0\n*END\n");
  const std::string e = error_reading(main);
  EXPECT_TRUE(contains(e, main + ":9: *INCLUDE_TRANSFORM: not supported")) << e;
}

}  // namespace
}  // namespace demfem::io
