// STL files into shared-vertex meshes: the binary form (an 80-byte header, a
// little-endian uint32 count, then per triangle the normal and three
// vertices as little-endian float32 and a 2-byte attribute), the ASCII form
// (solid / facet normal / outer loop / 3 x vertex / endloop / endfacet /
// endsolid), then the merge of equal vertices and the checks of each
// triangle.
#include "stl_reader.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "demfem/base/status.hpp"

namespace demfem::io {
namespace {

constexpr uint64_t kHeader = 84;    // 80 bytes of header and the uint32 count
constexpr uint64_t kTriangle = 50;  // 12 float32 and the uint16 attribute
// Corner references (3 per triangle) are uint32 and node indices int32.
constexpr uint64_t kMaxTriangles = ((uint64_t{1} << 31) - 1) / 3;

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";  // UTF-8's, which some editors write

[[noreturn]] void refuse(const std::string& msg) { throw Error(Status::InvalidInput, msg); }

std::string num(uint64_t v) { return std::to_string(v); }

std::string point(const Vec3& x) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", x.x, x.y, x.z);
  return buf;
}

uint32_t le32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return uint32_t{u[0]} | uint32_t{u[1]} << 8 | uint32_t{u[2]} << 16 | uint32_t{u[3]} << 24;
}

// The corners of the triangles as read (3 per triangle, scaled), and for an
// ASCII file the line each facet starts on (for the messages of the checks).
struct Corners {
  std::vector<Vec3> x;
  std::vector<int> line;
};

// Why coordinate f, x once scaled, cannot be used, or nullptr. (Messages
// are made only on an error: a file holds millions of coordinates.)
const char* unusable(float f, double x) {
  if (std::isnan(f)) return "is not finite (NaN)";
  if (std::isinf(f)) return "is not finite (infinite)";
  if (!std::isfinite(x)) return "is beyond the range of a double once multiplied by SCALE";
  return nullptr;
}

// "vertex 2: y" (v 1..3) or "the normal's y" (v 0), for the messages.
std::string coordinate(size_t v, size_t k) {
  const std::string c(1, "xyz"[k]);
  return v == 0 ? "the normal's " + c : "vertex " + num(v) + ": " + c;
}

void read_binary(std::string_view b, const std::string& name, double scale, Corners& out) {
  const uint64_t count = le32(b.data() + 80);
  if (count > kMaxTriangles) refuse(name + ": " + num(count) + " triangles: more than " + num(kMaxTriangles));
  out.x.resize(3 * count);
  for (uint64_t t = 0; t < count; ++t) {
    const char* p = b.data() + kHeader + kTriangle * t + 12;  // past the normal
    for (size_t v = 0; v < 3; ++v) {
      double c[3];
      for (size_t k = 0; k < 3; ++k) {
        const float f = std::bit_cast<float>(le32(p + 12 * v + 4 * k));
        c[k] = static_cast<double>(f) * scale;
        if (const char* why = unusable(f, c[k]))
          refuse(name + ": triangle " + num(t + 1) + ": " + coordinate(v + 1, k) + " " + why);
        c[k] += 0.0;  // -0.0 becomes 0.0: a vertex's position does not depend on which copy came first
      }
      out.x[3 * t + v] = {c[0], c[1], c[2]};
    }
  }
}

// The ASCII form, token by token (whitespace-separated), keywords in any case.
class AsciiReader {
 public:
  AsciiReader(std::string_view s, const std::string& name, double scale, Corners& out)
      : s_(s), name_(name), scale_(scale), out_(out) {}

  void read() {
    if (s_.substr(0, 3) == kByteOrderMark) pos_ = 3;
    std::string_view tok = next();
    while (true) {
      if (!is(tok, "solid")) fail("expected 'solid', found '" + shown(tok) + "'");
      skip_line();  // the solid's name
      while (true) {
        tok = next();
        if (tok.empty())
          fail_at_end("the file ends without 'endsolid'" +
                      (triangles_ ? " after triangle " + num(triangles_) : std::string()) + " (truncated?)");
        if (is(tok, "endsolid")) break;
        if (!is(tok, "facet")) fail("expected 'facet' or 'endsolid', found '" + shown(tok) + "'");
        facet();
      }
      skip_line();  // the name after endsolid
      tok = next();
      if (tok.empty()) return;  // one solid or more, each ended
    }
  }

 private:
  void facet() {
    ++triangles_;
    in_facet_ = true;
    if (triangles_ > kMaxTriangles) fail("more than " + num(kMaxTriangles) + " triangles");
    out_.line.push_back(token_line_);
    expect("normal");
    for (size_t k = 0; k < 3; ++k) number(0, k);  // checked, not used
    expect("outer");
    expect("loop");
    for (size_t v = 0; v < 3; ++v) {
      expect("vertex");
      double c[3];
      for (size_t k = 0; k < 3; ++k) {
        const float f = number(v + 1, k);
        c[k] = static_cast<double>(f) * scale_;
        if (const char* why = unusable(f, c[k])) fail(coordinate(v + 1, k) + " " + why);
        c[k] += 0.0;  // as in a binary file
      }
      out_.x.push_back({c[0], c[1], c[2]});
    }
    expect("endloop");
    expect("endfacet");
    in_facet_ = false;
  }

  // The next token, empty at the end of the text.
  std::string_view next() {
    while (pos_ < s_.size() && blank(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const size_t from = pos_;
    while (pos_ < s_.size() && !blank(s_[pos_])) ++pos_;
    if (pos_ > from) token_line_ = line_;
    return s_.substr(from, pos_ - from);
  }
  // The C locale's white space, without its function call per character.
  static bool blank(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
  void skip_line() {
    while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
  }
  static bool is(std::string_view tok, std::string_view word) {
    if (tok.size() != word.size()) return false;
    for (size_t k = 0; k < tok.size(); ++k)
      if (std::tolower(static_cast<unsigned char>(tok[k])) != word[k]) return false;
    return true;
  }
  static std::string shown(std::string_view tok) {
    return tok.size() > 40 ? std::string(tok.substr(0, 40)) + "..." : std::string(tok);
  }
  void expect(std::string_view word) {
    const std::string_view tok = next();
    if (tok.empty()) truncated();
    if (!is(tok, word)) fail("expected '" + std::string(word) + "', found '" + shown(tok) + "'");
  }
  // A number as the format writes it, rounded to single precision: a value
  // beyond a float's range is refused (it would be infinite), one below
  // its smallest is rounded as any other.
  // `v`, `k`: which (coordinate(v, k)), for the messages.
  float number(size_t v, size_t k) {
    std::string_view tok = next();
    if (tok.empty()) truncated();
    const std::string_view given = tok;
    if (tok.size() > 1 && tok[0] == '+' && tok[1] != '-' && tok[1] != '+') tok.remove_prefix(1);
    const char* end = tok.data() + tok.size();
    auto what = [&] { return coordinate(v, k) + " '" + shown(given) + "'"; };
    float f = 0.0f;
    const auto [at, ec] = std::from_chars(tok.data(), end, f, std::chars_format::general);
    if (at == end && ec == std::errc()) {
      if (!std::isfinite(f)) fail(what() + " is not finite");
      return f;
    }
    if (at == end && ec == std::errc::result_out_of_range) {
      double d = 0.0;
      const auto [at2, ec2] = std::from_chars(tok.data(), end, d, std::chars_format::general);
      if (at2 == end && ec2 == std::errc() && std::fabs(d) < 1.0) return static_cast<float>(d);
      fail(what() + " is beyond the range of single precision (not finite)");
    }
    fail(what() + " is not a number");
  }

  [[noreturn]] void fail(const std::string& msg) const {
    refuse(name_ + ":" + std::to_string(token_line_) + ": " +
           (in_facet_ ? "triangle " + num(triangles_) + ": " : std::string()) + msg);
  }
  [[noreturn]] void fail_at_end(const std::string& msg) const {
    refuse(name_ + ":" + std::to_string(token_line_) + ": " + msg);
  }
  [[noreturn]] void truncated() const { fail("the file ends inside the facet (truncated)"); }

  std::string_view s_;
  const std::string& name_;
  double scale_;
  Corners& out_;
  size_t pos_ = 0;
  int line_ = 1;        // of the reading position
  int token_line_ = 1;  // of the last token (at the end: the file's last)
  uint64_t triangles_ = 0;
  bool in_facet_ = false;  // between 'facet' and 'endfacet' of triangle triangles_
};

bool starts_with_solid(std::string_view b) {
  if (b.substr(0, 3) == kByteOrderMark) b.remove_prefix(3);
  size_t k = 0;
  while (k < b.size() && std::isspace(static_cast<unsigned char>(b[k]))) ++k;
  if (b.size() - k < 5) return false;
  for (size_t q = 0; q < 5; ++q)
    if (std::tolower(static_cast<unsigned char>(b[k + q])) != "solid"[q]) return false;
  return true;
}

// Equal corners become one vertex: the corners sorted by their coordinates
// (then by their order, so that each run starts with its first use), a
// vertex per run, numbered by first use. -0.0 and 0.0 are one coordinate.
StlMesh merge(const Corners& c) {
  struct Key {
    Vec3 x;
    uint32_t ref;
  };
  const size_t n = c.x.size();
  std::vector<uint32_t> run(n);
  size_t runs = 0;
  {
    std::vector<Key> keys(n);
    for (size_t r = 0; r < n; ++r) keys[r] = {c.x[r], static_cast<uint32_t>(r)};
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
      if (a.x.x != b.x.x) return a.x.x < b.x.x;
      if (a.x.y != b.x.y) return a.x.y < b.x.y;
      if (a.x.z != b.x.z) return a.x.z < b.x.z;
      return a.ref < b.ref;
    });
    for (size_t k = 0; k < n; ++k) {
      if (k > 0 && (keys[k].x.x != keys[k - 1].x.x || keys[k].x.y != keys[k - 1].x.y ||
                    keys[k].x.z != keys[k - 1].x.z))
        ++runs;
      run[keys[k].ref] = static_cast<uint32_t>(runs);
    }
    if (n > 0) ++runs;
  }
  StlMesh m;
  std::vector<int32_t> vertex_of(runs, -1);
  m.vertices.reserve(runs);
  m.triangles.resize(n / 3);
  for (size_t r = 0; r < n; ++r) {
    int32_t& v = vertex_of[run[r]];
    if (v < 0) {
      v = static_cast<int32_t>(m.vertices.size());
      m.vertices.push_back(c.x[r]);
    }
    m.triangles[r / 3][r % 3] = v;
  }
  return m;
}

// Two corners on one vertex, or (to round-off) zero area: the coupling's
// sliver test, |(b - a) x (c - a)| <= 1e-12 (longest edge)^2.
void check_triangles(const StlMesh& m, const Corners& c, const std::string& name) {
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const std::array<int32_t, 3>& v = m.triangles[t];
    auto where = [&] {
      std::string s = name;
      if (!c.line.empty()) {
        s += ':';
        s += std::to_string(c.line[t]);
      }
      return s + ": triangle " + num(t + 1) + ": degenerate: ";
    };
    for (size_t a = 0; a < 3; ++a)
      for (size_t b = a + 1; b < 3; ++b)
        if (v[a] == v[b])
          refuse(where() + "vertices " + num(a + 1) + " and " + num(b + 1) + " are the same point " +
                 point(m.vertices[static_cast<size_t>(v[a])]));
    const Vec3& x0 = m.vertices[static_cast<size_t>(v[0])];
    const Vec3& x1 = m.vertices[static_cast<size_t>(v[1])];
    const Vec3& x2 = m.vertices[static_cast<size_t>(v[2])];
    const double longest2 = std::max({norm2(x1 - x0), norm2(x2 - x1), norm2(x0 - x2)});
    if (!(norm(cross(x1 - x0, x2 - x0)) > 1e-12 * longest2))
      refuse(where() + "zero area (its vertices " + point(x0) + ", " + point(x1) + ", " + point(x2) +
             " are on one line)");
  }
}

}  // namespace

StlMesh parse_stl(std::string_view bytes, const std::string& name, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) refuse(name + ": the scale must be positive and finite");
  const uint64_t size = bytes.size();
  if (size == 0) refuse(name + ": the file is empty");
  const uint64_t count = size >= kHeader ? le32(bytes.data() + 80) : 0;
  const bool binary = size >= kHeader && kHeader + kTriangle * count == size;
  const bool text = std::memchr(bytes.data(), 0, bytes.size()) == nullptr;
  Corners corners;
  if (binary) {
    read_binary(bytes, name, scale, corners);
  } else if (text && starts_with_solid(bytes)) {
    AsciiReader(bytes, name, scale, corners).read();
  } else if (text) {
    refuse(name + ": not an STL file: its size (" + num(size) +
           " bytes) is not that of a binary STL (84 + 50 bytes per triangle of its header's count), and an "
           "ASCII STL starts with 'solid'");
  } else if (size < kHeader) {
    refuse(name + ": truncated: " + num(size) + " bytes, fewer than the 84-byte header of a binary STL");
  } else {
    const uint64_t expected = kHeader + kTriangle * count;
    const uint64_t whole = (size - kHeader) / kTriangle, rest = (size - kHeader) % kTriangle;
    if (size < expected)
      refuse(name + ": truncated: the header counts " + num(count) + " triangles (" + num(expected) +
             " bytes), the file has " + num(size) + " bytes: it ends " + (rest ? "inside" : "before") +
             " triangle " + num(whole + 1));
    refuse(name + ": the header's triangle count (" + num(count) +
           ") disagrees with the file's size: " + num(size) + " bytes hold " + num(whole) + " triangles" +
           (rest ? " and " + num(rest) + " bytes" : std::string()) +
           " after the 84-byte header (a wrong count, or bytes after triangle " + num(count) + ")");
  }
  if (corners.x.empty()) refuse(name + ": the file holds no triangles");
  StlMesh m = merge(corners);
  m.binary = binary;
  check_triangles(m, corners, name);
  return m;
}

std::string read_stl_bytes(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string key = fs::weakly_canonical(path, ec).string();
  // As *INCLUDE: only a regular file; a FIFO, a device or a kernel file
  // (/proc/kmsg) could block forever.
  const bool kernel = key.rfind("/proc/", 0) == 0 || key.rfind("/sys/", 0) == 0 || key.rfind("/dev/", 0) == 0;
  if (!fs::exists(path, ec)) refuse(path + ": cannot open the file (it does not exist)");
  if (kernel || !fs::is_regular_file(path, ec)) refuse(path + ": not a regular file");
  const uintmax_t size = fs::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) refuse(path + ": cannot open the file");
  std::string bytes(static_cast<size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<uintmax_t>(in.gcount()) != size || in.bad()) refuse(path + ": cannot read the file");
  return bytes;
}

StlMesh read_stl(const std::string& path, double scale) {
  return parse_stl(read_stl_bytes(path), path, scale);
}

}  // namespace demfem::io
