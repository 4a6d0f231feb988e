// Checks *DEMFEM_SURFACE_STL (io/src/stl_reader.cpp, stl_keyword.cpp and its
// build in fem_build.cpp): a binary and an ASCII file of one mesh give the
// same model and the same run; equal vertices are merged; every bad file is
// refused naming the deck's line, the file and the triangle (or its line);
// the part carries a resting sphere's weight, moves under a prescribed motion
// or a servo like any *MAT_RIGID part, and travels with a checkpoint; SCALE;
// a *PART may define the part; the new ids lie above the deck's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "checkpoint_support.hpp"
#include "demfem/io/checkpoint.hpp"
#include "demfem/io/deck.hpp"
#include "demfem/world/world.hpp"
#include "support/deck_text.hpp"
#include "support/io_support.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;
using Tri = std::array<std::array<float, 3>, 3>;

// The square [0, s]^2 at z = 0 as two triangles (1-2-3, 1-3-4: normal +z).
std::vector<Tri> square(float s = 1.0f) {
  return {Tri{{{0, 0, 0}, {s, 0, 0}, {s, s, 0}}}, Tri{{{0, 0, 0}, {s, s, 0}, {0, s, 0}}}};
}

// An n x n grid of squares of side h, two triangles each, z = slope (x +
// 2 y) (coordinates that are not binary fractions: single precision matters).
std::vector<Tri> grid(int n, float h, float slope = 0.01f) {
  std::vector<Tri> t;
  auto at = [&](int i, int j) {
    return std::array<float, 3>{static_cast<float>(i) * h, static_cast<float>(j) * h,
                                slope * static_cast<float>(i + 2 * j) * h};
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return t;
}

void put32(std::string& s, uint32_t v) {
  for (int k = 0; k < 4; ++k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

// A binary STL whose header counts `count` triangles; the header's text
// starts with "solid", as some writers' do, padded with `pad`.
std::string binary_stl(const std::vector<Tri>& tris, uint32_t count, char pad = '\0') {
  std::string s = "solid binary";
  s.resize(80, pad);
  put32(s, count);
  for (const Tri& t : tris) {
    for (int k = 0; k < 3; ++k) put32(s, 0);  // the normal: not read
    for (const auto& v : t)
      for (float c : v) put32(s, std::bit_cast<uint32_t>(c));
    s.append(2, '\0');
  }
  return s;
}
std::string binary_stl(const std::vector<Tri>& tris) {
  return binary_stl(tris, static_cast<uint32_t>(tris.size()));
}

// Every float written with 9 significant digits: it reads back to itself.
std::string ascii_stl(const std::vector<Tri>& tris) {
  std::string s = "solid test\n";
  char line[128];
  for (const Tri& t : tris) {
    s += "  facet normal 0 0 1\n    outer loop\n";
    for (const auto& v : t) {
      std::snprintf(line, sizeof line, "      vertex %.9g %.9g %.9g\n", static_cast<double>(v[0]),
                    static_cast<double>(v[1]), static_cast<double>(v[2]));
      s += line;
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid test\n";
}

// The deck: a fixed *MAT_RIGID STL part 10 (material 1, `card` its
// *DEMFEM_SURFACE_STL card at line 10, `con` CMO, CON1, CON2), three
// spheres of part 2 just above it, coupled (SFT 0: the contact face on the
// triangles), under gravity; `extra` before *END.
Lines plate_deck(const std::string& card, const Lines& extra = {}, const std::string& con = "1,7,7") {
  Lines l = {"*KEYWORD",                        // 1
             "*CONTROL_TERMINATION",            // 2
             "1.0",                             // 3
             "*LOAD_BODY_Z",                    // 4
             "0,9.81",                          // 5
             "*MAT_RIGID",                      // 6
             "1,7850,2e11,0.3",                 // 7
             con,                               // 8
             "*DEMFEM_SURFACE_STL",             // 9
             card,                              // 10
             "*MAT_ELASTIC",                    // 11
             "2,2500,1e7,0.3",                  // 12
             "*PART",                           // 13
             "balls",                           // 14
             "2,0,2",                           // 15
             "*CONTROL_DISCRETE_ELEMENT",       // 16
             "0.5,0.3,0.5,0.02,0.01,0.2857",    // 17
             "*NODE",                           // 18
             "1,0.3,0.4,0.011",                 // 19
             "2,0.6,0.5,0.02",                  // 20
             "3,0.7,0.25,0.03",                 // 21
             "*ELEMENT_DISCRETE_SPHERE",        // 22
             "1,2,0,0,0.01",                    // 23
             "2,2,0,0,0.01",                    // 24
             "3,2,0,0,0.01",                    // 25
             "*DEFINE_DE_TO_SURFACE_COUPLING",  // 26
             "2,10,3,1",                        // 27: the spheres of part 2, the surface part 10
             "0.3,0,0.5",                       // 28: FRICS, FRICD, DAMP
             "1,0"};                            // 29: SFP, SFT
  l.insert(l.end(), extra.begin(), extra.end());
  l.push_back("*END");
  return l;
}

constexpr int kCardLine = 10;

// 1-based line of the first line equal to `text`.
int line_of(const Lines& lines, const std::string& text) {
  for (size_t k = 0; k < lines.size(); ++k)
    if (lines[k] == text) return static_cast<int>(k + 1);
  ADD_FAILURE() << "no line '" << text << "'";
  return 0;
}

class StlFiles : public TempDir {
 protected:
  std::string put(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
  std::string deck_path() const { return (dir / "plate.k").string(); }
  world::WorldModel deck(const Lines& lines) const {
    std::ofstream(deck_path()) << join(lines);
    return read_deck(deck_path());
  }
  // The message of the deck's error (InvalidInput), "" and a failure if none.
  std::string error(const Lines& lines) const {
    try {
      deck(lines);
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::InvalidInput) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
  }
  // The error of `bytes` as the STL file bad.stl of part 10; it names the
  // deck's line and the file.
  std::string refused(const std::string& bytes) const {
    put("bad.stl", bytes);
    const std::string msg = error(plate_deck("10,bad.stl,,1"));
    EXPECT_TRUE(contains(msg, deck_path() + ":" + std::to_string(kCardLine) +
                                  ": *DEMFEM_SURFACE_STL: part 10: " + (dir / "bad.stl").string()))
        << msg;
    return msg;
  }
};

void expect_same_model(const fem::Model& a, const fem::Model& b) {
  ASSERT_EQ(a.nodes(), b.nodes());
  EXPECT_EQ(a.node_id, b.node_id);
  EXPECT_EQ(std::memcmp(a.x0.data(), b.x0.data(), a.x0.size() * sizeof(Vec3)), 0)
      << "positions differ in bits";
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (size_t k = 0; k < a.blocks.size(); ++k) {
    EXPECT_EQ(a.blocks[k].part, b.blocks[k].part);
    EXPECT_EQ(a.blocks[k].id, b.blocks[k].id);
    EXPECT_EQ(a.blocks[k].node, b.blocks[k].node);
    EXPECT_EQ(a.blocks[k].thickness, b.blocks[k].thickness);
  }
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (size_t k = 0; k < a.parts.size(); ++k) EXPECT_EQ(a.parts[k].id, b.parts[k].id);
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// --- the mesh -----------------------------------------------------------

TEST_F(StlFiles, BinaryAndAsciiOfOneMeshGiveTheSameModelAndTheSameRun) {
  // A 1.2 m square of 32 triangles sloping down from the origin; the
  // binary file's header is text, "solid binary" and blanks.
  const std::vector<Tri> mesh = grid(4, 0.3f, -0.001f);
  put("bin.stl", binary_stl(mesh, 32, ' '));
  put("txt.stl", ascii_stl(mesh));
  const world::WorldModel from_binary = deck(plate_deck("10,bin.stl,,1"));
  const world::WorldModel from_ascii = deck(plate_deck("10,txt.stl,,1"));
  expect_same_model(from_binary.fem, from_ascii.fem);
  EXPECT_EQ(from_binary.fem.nodes(), 25u);  // 5 x 5, shared
  ASSERT_EQ(from_binary.fem.blocks.size(), 1u);
  EXPECT_EQ(from_binary.fem.blocks[0].size(), 32u);
  // The first triangle's vertices, as the file has them (single precision).
  const fem::Model& m = from_binary.fem;
  EXPECT_EQ(m.x0[0].x, 0.0);
  EXPECT_EQ(m.x0[1].x, static_cast<double>(0.3f));
  EXPECT_EQ(m.x0[2].z, static_cast<double>(-0.001f * 3 * 0.3f));

  world::World a(from_binary), b(from_ascii);
  while (a.steps() < 300) {
    ASSERT_EQ(a.step(), Status::Ok) << a.last_error();
    ASSERT_EQ(b.step(), Status::Ok) << b.last_error();
  }
  EXPECT_GT(a.couplings()[0].contacts(), 0) << "the spheres reached the plate";
  EXPECT_TRUE(same_bits(a.dem().particles().x, b.dem().particles().x));
  EXPECT_TRUE(same_bits(a.dem().particles().v, b.dem().particles().v));
  EXPECT_TRUE(same_bits(a.fem()->positions(), b.fem()->positions()));
  EXPECT_EQ(a.couplings()[0].surface_forces()[0].force.z, b.couplings()[0].surface_forces()[0].force.z);
}

TEST_F(StlFiles, EqualVerticesAreMergedSoTrianglesShareTheirEdges) {
  put("square.stl", binary_stl(square()));
  const fem::Model m = deck(plate_deck("10,square.stl,,1")).fem;
  ASSERT_EQ(m.nodes(), 4u) << "6 corners, 4 vertices";
  ASSERT_EQ(m.blocks.size(), 1u);
  const fem::ElementBlock& b = m.blocks[0];
  ASSERT_EQ(b.size(), 2u);
  // Numbered by first use; the diagonal 1-3 is the edge both share.
  EXPECT_EQ(b.node[0], (std::array<int32_t, 4>{0, 1, 2, 2}));
  EXPECT_EQ(b.node[1], (std::array<int32_t, 4>{0, 2, 3, 3}));
  EXPECT_TRUE(b.triangle(0));
  EXPECT_EQ(m.x0[3].x, 0.0);
  EXPECT_EQ(m.x0[3].y, 1.0);
  // -0.0 and 0.0 are one coordinate.
  std::vector<Tri> signed_zero = square();
  signed_zero[1][0] = {-0.0f, 0.0f, -0.0f};
  put("signed.stl", ascii_stl(signed_zero));
  EXPECT_EQ(deck(plate_deck("10,signed.stl,,1")).fem.nodes(), 4u);
}

TEST_F(StlFiles, AsciiFilesOfAnyCaseAndOfSeveralSolidsRead) {
  // Upper-case keywords, CRLF line ends, signs and exponents, a byte order
  // mark, and the square's triangles in two solids: the same nodes.
  const std::string text =
      "\xEF\xBB\xBFSOLID first\r\n FACET NORMAL 0 0 1\r\n OUTER LOOP\r\n VERTEX 0 0 0\r\n"
      " VERTEX +1.0e0 0 0\r\n VERTEX 1 1E0 -0\r\n ENDLOOP\r\n ENDFACET\r\nENDSOLID first\r\n"
      "solid second\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 1 0\n vertex 0 10e-1 0\n"
      " endloop\n endfacet\nendsolid\n";
  put("two.stl", text);
  put("square.stl", binary_stl(square()));
  expect_same_model(deck(plate_deck("10,two.stl,,1")).fem, deck(plate_deck("10,square.stl,,1")).fem);
}

TEST_F(StlFiles, ScaleMultipliesTheCoordinates) {
  // The same square in mm and in m.
  const std::vector<Tri> mm = grid(4, 250.0f, 0.0f), m = grid(4, 0.25f, 0.0f);
  put("mm.stl", binary_stl(mm));
  put("m.stl", ascii_stl(m));
  const fem::Model in_mm = deck(plate_deck("10,mm.stl,0.001,1")).fem;
  const fem::Model in_m = deck(plate_deck("10,m.stl,,1")).fem;
  expect_same_model(in_mm, in_m);
  EXPECT_EQ(in_mm.x0[1].x, 0.25);
  // Fixed columns: PID 10, FILE 50, SCALE 10, MID 10; SCALE 0 means 1.
  const std::string fixed =
      fixed_card({{"10", 10}}) + "m.stl" + std::string(45, ' ') + fixed_card({{"0", 10}, {"1", 10}});
  expect_same_model(deck(plate_deck(fixed)).fem, in_m);
}

TEST_F(StlFiles, LargeMeshesLoadInSeconds) {
  // 180 000 triangles (9 MB): the merge is a sort.
  put("big.stl", binary_stl(grid(300, 0.01f)));
  const auto t0 = std::chrono::steady_clock::now();
  const world::WorldModel d = deck({"*KEYWORD", "*CONTROL_TERMINATION", "1.0", "*MAT_RIGID",
                                    "1,7850,2e11,0.3", "*DEMFEM_SURFACE_STL", "10,big.stl,,1", "*END"});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(d.fem.nodes(), 301u * 301u);
  ASSERT_EQ(d.fem.blocks.size(), 1u);
  EXPECT_EQ(d.fem.blocks[0].size(), 180000u);
  EXPECT_LT(seconds, 20.0);
  RecordProperty("load_seconds", std::to_string(seconds));
}

TEST_F(StlFiles, TheDocumentedExampleReadsAndFileIsRelativeToTheCardsFile) {
  // docs/keywords.md's example, fixed columns, in a file *INCLUDEd from a
  // subfolder: FILE is taken from that file's folder.
  fs::create_directories(dir / "parts" / "geometry");
  put("parts/geometry/hopper.stl", binary_stl(grid(4, 250.0f, 0.0f)));
  const Lines example = {"*MAT_RIGID",
                         "$      MID        RO         E        PR",
                         "         1    7850.0    2.0e11       0.3",
                         "$      CMO      CON1      CON2",
                         "         1         7         7",
                         "*DEMFEM_SURFACE_STL",
                         "$      PID  FILE                                                 SCALE       MID",
                         "        10  geometry/hopper.stl                                  0.001         1",
                         "*DEFINE_DE_TO_SURFACE_COUPLING",
                         "$    DESID    SURFID    DESTYP   SURFTYP",
                         "         2        10         3         1",
                         "$    FRICS     FRICD      DAMP",
                         "       0.3      0.01       0.2",
                         "$      SFP       SFT",
                         "       1.0       0.0"};
  Lines parts = {"*KEYWORD"};
  parts.insert(parts.end(), example.begin(), example.end());
  parts.push_back("*END");
  put("parts/hopper.k", join(parts));
  // The plate deck with its *MAT_RIGID, *DEMFEM_SURFACE_STL and coupling
  // replaced by the example's.
  Lines lines = plate_deck("");
  const size_t a = static_cast<size_t>(line_of(lines, "*MAT_RIGID")) - 1;
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(a),
              lines.begin() + static_cast<std::ptrdiff_t>(a + 5));
  const size_t c = static_cast<size_t>(line_of(lines, "*DEFINE_DE_TO_SURFACE_COUPLING")) - 1;
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(c),
              lines.begin() + static_cast<std::ptrdiff_t>(c + 4));
  lines.insert(lines.end() - 1, {"*INCLUDE", "parts/hopper.k"});
  const world::WorldModel d = deck(lines);
  EXPECT_EQ(d.fem.nodes(), 25u);
  EXPECT_EQ(d.fem.x0[1].x, 0.25);
  ASSERT_EQ(d.couplings.size(), 1u);
  EXPECT_EQ(d.couplings[0].sft, 0.0);
  // Among the deck's files: the deck, the included file, the STL file.
  ASSERT_EQ(d.sources.size(), 3u);
  EXPECT_EQ(d.sources[1].path, (dir / "parts" / "geometry" / "hopper.stl").string());
  EXPECT_EQ(d.sources[2].path, (dir / "parts" / "hopper.k").string());
}

// --- bad files ----------------------------------------------------------

TEST_F(StlFiles, AMissingOrUnreadableFileIsRefused) {
  const std::string msg = error(plate_deck("10,missing.stl,,1"));
  EXPECT_TRUE(
      contains(msg, "plate.k:10: *DEMFEM_SURFACE_STL: part 10: field FILE 'missing.stl': cannot open " +
                        (dir / "missing.stl").string()))
      << msg;
  EXPECT_TRUE(contains(msg, "relative FILE is taken from the folder of " + deck_path())) << msg;
  fs::create_directory(dir / "folder.stl");
  EXPECT_TRUE(contains(error(plate_deck("10,folder.stl,,1")), "not a regular file"));
  EXPECT_TRUE(contains(error(plate_deck("10,/dev/zero,,1")), "not a regular file"));
  EXPECT_TRUE(contains(refused(""), "the file is empty"));
}

TEST_F(StlFiles, ATruncatedBinaryFileIsRefusedNamingTheTriangle) {
  const std::string whole = binary_stl(grid(2, 0.5f));  // 8 triangles
  std::string msg = refused(whole.substr(0, whole.size() - 20));
  EXPECT_TRUE(contains(msg,
                       "truncated: the header counts 8 triangles (484 bytes), the file has 464 bytes: it "
                       "ends inside triangle 8"))
      << msg;
  msg = refused(whole.substr(0, 84 + 50 * 5));
  EXPECT_TRUE(contains(msg, "ends before triangle 6")) << msg;
  msg = refused(whole.substr(0, 60));
  EXPECT_TRUE(contains(msg, "truncated: 60 bytes, fewer than the 84-byte header")) << msg;
}

TEST_F(StlFiles, AWrongTriangleCountIsRefused) {
  const std::vector<Tri> two = square();
  std::string msg = refused(binary_stl(two, 1));  // a count below the file's triangles
  EXPECT_TRUE(contains(msg,
                       "the header's triangle count (1) disagrees with the file's size: 184 bytes hold 2 "
                       "triangles after the 84-byte header (a wrong count, or bytes after triangle 1)"))
      << msg;
  msg = refused(binary_stl(two, 3));  // above: the file ends early
  EXPECT_TRUE(contains(msg, "truncated: the header counts 3 triangles")) << msg;
  EXPECT_TRUE(contains(msg, "ends before triangle 3")) << msg;
  msg = refused(binary_stl(two) + "xyz");  // bytes after the last triangle
  EXPECT_TRUE(contains(msg, "hold 2 triangles and 3 bytes")) << msg;
}

TEST_F(StlFiles, ATruncatedAsciiFileIsRefusedNamingTheTriangleAndTheLine) {
  const std::string whole = ascii_stl(square());
  // Cut after the second facet's first vertex (line 11).
  const size_t cut = whole.find("vertex", whole.find("facet", whole.find("endfacet")));
  std::string msg = refused(whole.substr(0, whole.find('\n', cut) + 1));
  EXPECT_TRUE(contains(msg, "bad.stl:11: triangle 2: the file ends inside the facet (truncated)")) << msg;
  // Cut after a whole facet: no endsolid.
  msg = refused(whole.substr(0, whole.find("endsolid")));
  EXPECT_TRUE(contains(msg, "the file ends without 'endsolid' after triangle 2 (truncated?)")) << msg;
}

TEST_F(StlFiles, ANumberThatDoesNotParseIsRefusedNamingItsLine) {
  std::string text = ascii_stl(square());
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1 0.5x 0");  // line 5
  const std::string msg = refused(text);
  EXPECT_TRUE(contains(msg, "bad.stl:5: triangle 1: vertex 2: y '0.5x' is not a number")) << msg;
  text = ascii_stl(square());
  text.replace(text.find("facet normal 0 0 1"), 18, "facet normal 0 0 one");
  EXPECT_TRUE(contains(refused(text), "bad.stl:2: triangle 1: the normal's z 'one' is not a number"));
  text = ascii_stl(square());
  text.replace(text.find("outer loop"), 10, "outer lop");
  EXPECT_TRUE(contains(refused(text), "bad.stl:3: triangle 1: expected 'loop', found 'lop'"));
  EXPECT_TRUE(contains(refused("this is not an STL file\n"), "not an STL file"));
}

TEST_F(StlFiles, NanOrInfiniteVerticesAreRefused) {
  std::vector<Tri> mesh = square();
  mesh[1][2][1] = std::numeric_limits<float>::quiet_NaN();
  std::string msg = refused(binary_stl(mesh));
  EXPECT_TRUE(contains(msg, "bad.stl: triangle 2: vertex 3: y is not finite (NaN)")) << msg;
  mesh = square();
  mesh[0][1][2] = -std::numeric_limits<float>::infinity();
  msg = refused(binary_stl(mesh));
  EXPECT_TRUE(contains(msg, "bad.stl: triangle 1: vertex 2: z is not finite (infinite)")) << msg;
  std::string text = ascii_stl(square());
  text.replace(text.find("vertex 0 1 0"), 12, "vertex 0 nan 0");  // line 13
  msg = refused(text);
  EXPECT_TRUE(contains(msg, "bad.stl:13: triangle 2: vertex 3: y 'nan' is not finite")) << msg;
  text = ascii_stl(square());
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1e39 0 0");  // beyond a float
  msg = refused(text);
  EXPECT_TRUE(
      contains(msg, "bad.stl:5: triangle 1: vertex 2: x '1e39' is beyond the range of single precision"))
      << msg;
}

TEST_F(StlFiles, DegenerateTrianglesAreRefused) {
  std::vector<Tri> mesh = square();
  mesh.push_back(Tri{{{0, 0, 0}, {0.5f, 0.5f, 0}, {1, 1, 0}}});  // on one line
  std::string msg = refused(binary_stl(mesh));
  EXPECT_TRUE(contains(msg, "bad.stl: triangle 3: degenerate: zero area")) << msg;
  mesh = square();
  mesh[1][2] = mesh[1][0];  // two vertices the same
  msg = refused(ascii_stl(mesh));
  EXPECT_TRUE(
      contains(msg, "bad.stl:9: triangle 2: degenerate: vertices 1 and 3 are the same point (0, 0, 0)"))
      << msg;
  // Different in the file, the same after merging (0.0 and -0.0).
  mesh = square();
  mesh[0][2] = {-0.0f, 0.0f, 0.0f};
  msg = refused(binary_stl(mesh));
  EXPECT_TRUE(contains(msg, "bad.stl: triangle 1: degenerate: vertices 1 and 3 are the same point")) << msg;
  EXPECT_TRUE(contains(refused(binary_stl({})), "the file holds no triangles"));
}

// --- the part -----------------------------------------------------------

TEST_F(StlFiles, ARestingSphereWeighsOnThePlate) {
  // Sphere 1 alone on the fixed square, 1 mm above it, settling under DAMP 0.5.
  put("square.stl", ascii_stl(square()));
  Lines lines = plate_deck("10,square.stl,,1");
  for (const char* gone : {"2,0.6,0.5,0.02", "3,0.7,0.25,0.03", "2,2,0,0,0.01", "3,2,0,0,0.01"})
    lines.erase(std::find(lines.begin(), lines.end(), gone));
  world::World w(deck(lines));
  while (w.time() < 0.6) ASSERT_EQ(w.step(), Status::Ok) << w.last_error();
  const double weight = 4.0 / 3.0 * std::numbers::pi * 1e-6 * 2500.0 * 9.81;
  ASSERT_EQ(w.couplings().size(), 1u);
  const std::vector<coupling::SurfaceForce>& f = w.couplings()[0].surface_forces();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].part_id, 10);
  EXPECT_NEAR(-f[0].force.z / weight, 1.0, 0.01);
  EXPECT_NEAR(f[0].force.x / weight, 0.0, 0.01);
  EXPECT_NEAR(w.dem().particles().x[0].z, 0.01, 1e-3) << "it rests on the triangles (SFT 0)";
  EXPECT_EQ(w.fem()->positions()[0].z, 0.0) << "the plate is fixed (CON1 = CON2 = 7)";
}

TEST_F(StlFiles, ThePartMovesAsAnyRigidPart) {
  put("square.stl", binary_stl(square()));
  // A prescribed velocity along z (free along z only: CON1 4, CON2 7).
  const Lines moved = plate_deck(
      "10,square.stl,,1",
      {"*BOUNDARY_PRESCRIBED_MOTION_RIGID", "10,3,0,5", "*DEFINE_CURVE", "5", "0,-0.05", "10,-0.05"},
      "1,4,7");
  const world::WorldModel d = deck(moved);
  ASSERT_EQ(d.fem.motions.size(), 1u);
  EXPECT_EQ(d.fem.motions[0].rigid_part, 0);
  world::World w(d);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(w.step(), Status::Ok) << w.last_error();
  for (const Vec3& x : w.fem()->positions()) EXPECT_NEAR(x.z, -0.05 * w.time(), 1e-12);
  // A servo: no contact force yet, so it drives the part at GAIN (0 - SF)
  // within VMAX.
  world::World s(deck(plate_deck("10,square.stl,,1", {"*DEMFEM_SERVO", "10,3,0,1.0,0.01,0.1"}, "1,4,7")));
  ASSERT_EQ(s.servos().size(), 1u);
  for (int k = 0; k < 5; ++k) ASSERT_EQ(s.step(), Status::Ok) << s.last_error();
  ASSERT_EQ(s.servo_force(0), 0.0) << "before the spheres land";
  EXPECT_DOUBLE_EQ(s.servo_velocity(0), -0.01);
  EXPECT_NEAR(s.fem()->positions()[2].z, -0.01 * s.time(), 1e-9);
}

TEST_F(StlFiles, ANewPartTakesMidAndAThicknessOfOnePercentOfItsSize) {
  put("square.stl", binary_stl(square(2.0f)));
  const fem::Model m = deck(plate_deck("10,square.stl,,1")).fem;
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].id, 10);
  EXPECT_EQ(m.parts[0].title, "square.stl");
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].kind, fem::MaterialKind::Rigid);
  EXPECT_EQ(m.materials[0].cmo, 1);
  EXPECT_EQ(m.materials[0].con1, 7);
  EXPECT_DOUBLE_EQ(m.blocks[0].thickness[0], 0.02);
}

TEST_F(StlFiles, APartDefinedByAPartTakesItsSectionsThickness) {
  put("square.stl", binary_stl(square()));
  const Lines part = {"*SECTION_SHELL", "3,2", "0.004", "*PART", "platen", "10,3,1"};
  Lines lines = plate_deck("10,square.stl", part);  // MID blank: the *PART's
  const fem::Model m = deck(lines).fem;
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].title, "platen");
  EXPECT_DOUBLE_EQ(m.blocks[0].thickness[1], 0.004);
  EXPECT_EQ(deck(plate_deck("10,square.stl,,1", part)).fem.nodes(), 4u);  // MID the *PART's: the same
  // With shells of its own too: one block, the deck's first.
  Lines with_shells = part;
  for (const char* l : {"*NODE", "40,0,0,1", "41,1,0,1", "42,1,1,1", "*ELEMENT_SHELL", "7,10,40,41,42"})
    with_shells.push_back(l);
  const fem::Model both = deck(plate_deck("10,square.stl", with_shells)).fem;
  ASSERT_EQ(both.blocks.size(), 1u);
  EXPECT_EQ(both.blocks[0].id, (std::vector<int64_t>{7, 8, 9}));
  EXPECT_EQ(both.nodes(), 7u);
  // Refused: another MID; a *PART that is not rigid.
  std::string msg = error(plate_deck("10,square.stl,,2", part));
  EXPECT_TRUE(contains(msg, "plate.k:10: *DEMFEM_SURFACE_STL: part 10 (*PART at " + deck_path())) << msg;
  EXPECT_TRUE(contains(msg, "has material 1, not MID 2: leave MID blank")) << msg;
  msg = error(plate_deck("10,square.stl", {"*SECTION_SHELL", "3,2", "0.004", "*PART", "platen", "10,3,2"}));
  EXPECT_TRUE(contains(msg, "is not a *MAT_RIGID part: the part of an STL file is a rigid body")) << msg;
}

TEST_F(StlFiles, NodeAndElementIdsLieAboveTheDecks) {
  put("square.stl", binary_stl(square()));
  // *NODE ids up to 50, a node set naming 60, an elastic shell 70, a
  // shell set naming 90.
  const world::WorldModel d = deck(plate_deck(
      "10,square.stl,,1", {"*SECTION_SHELL", "3,2", "0.01", "*PART", "sheet", "5,3,2", "*NODE", "40,0,0,-1",
                           "41,1,0,-1", "50,0,1,-1", "*ELEMENT_SHELL", "70,5,40,41,50", "*SET_NODE_LIST", "1",
                           "1,60", "*SET_SHELL_LIST", "1", "90"}));
  const fem::Model& m = d.fem;
  EXPECT_EQ(m.node_id, (std::vector<int64_t>{40, 41, 50, 61, 62, 63, 64}));
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].id, (std::vector<int64_t>{70}));
  EXPECT_EQ(m.blocks[1].id, (std::vector<int64_t>{91, 92}));
  EXPECT_EQ(m.parts[static_cast<size_t>(m.blocks[1].part)].id, 10);
  EXPECT_GT(d.dem.first_injected_id, 64) << "injected spheres are numbered above the STL's nodes";
  // The deck cannot name them: node 61 is not the deck's.
  const std::string msg = error(plate_deck("10,square.stl,,1", {"*BOUNDARY_SPC_NODE", "61,0,1,1,1"}));
  EXPECT_TRUE(contains(msg, "node 61 is not defined (*NODE)")) << msg;
}

TEST_F(StlFiles, BadCardsAreRefusedNamingTheField) {
  put("square.stl", binary_stl(square()));
  auto err = [&](const std::string& card, const Lines& extra = {}) { return error(plate_deck(card, extra)); };
  const std::string at = "plate.k:10: *DEMFEM_SURFACE_STL: ";
  EXPECT_TRUE(contains(err("0,square.stl,,1"), at + "field PID must be a positive part id"));
  EXPECT_TRUE(contains(err("10,,,1"), at + "part 10: field FILE is required"));
  EXPECT_TRUE(contains(err("10,square.stl,-1,1"), at + "part 10: field SCALE must be positive"));
  EXPECT_TRUE(contains(err("10,square.stl"), at + "part 10: field MID is required"));
  EXPECT_TRUE(contains(err("10,square.stl,,2"), at + "part 10: material 2 is a *MAT_ELASTIC"));
  EXPECT_TRUE(contains(err("10,square.stl,,9"), at + "part 10: material 9 is not defined (*MAT_RIGID)"));
  EXPECT_TRUE(contains(err("2,square.stl,,1"), at + "part 2 is a *PART of spheres"));
  EXPECT_TRUE(contains(err("10,square.stl,,1", {"*DEMFEM_SURFACE_STL", "10,square.stl,,1"}),
                       "part 10 is given twice (also at " + deck_path() + ":10)"));
  const std::string msg = err(
      "10,square.stl,,1", {"*NODE", "40,0,0,1", "41,1,0,1", "42,1,1,1", "*ELEMENT_SHELL", "7,10,40,41,42"});
  EXPECT_TRUE(contains(msg, "element 7: part 10 is the part of a *DEMFEM_SURFACE_STL")) << msg;
}

TEST_F(StlFiles, TheFileTravelsWithTheCheckpoint) {
  put("square.stl", binary_stl(square()));
  std::ofstream(deck_path()) << join(plate_deck("10,square.stl,,1"));
  world::World whole(read_deck(deck_path()));
  run(whole, 200);
  world::World first(read_deck(deck_path()));
  ASSERT_EQ(first.deck_sources().size(), 2u);
  EXPECT_EQ(first.deck_sources()[1].path, (dir / "square.stl").string());
  EXPECT_EQ(first.deck_sources()[1].text, binary_stl(square())) << "its bytes, NULs and all";
  run(first, 100);
  const std::string file = (dir / "c.h5").string();
  write_checkpoint(file, first);
  fs::remove(dir / "square.stl");
  fs::remove(deck_path());
  world::World resumed(parse_deck_sources(read_checkpoint_deck(file)));
  read_checkpoint(file, resumed);
  run(resumed, 100);
  expect_same_state(whole, resumed);
}

}  // namespace
}  // namespace demfem::io
