#include "demfem/io/keyword_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <istream>
#include <iterator>
#include <limits>
#include <sstream>

namespace demfem::io {
namespace {

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

// A number as a deck writes it: [sign] digits [. digits] [exponent], the
// exponent e/E/d/D [sign] digits or, Fortran's way, a bare sign and digits
// ("1.5-3" = 1.5e-3), which LS-DYNA accepts. Nothing else: strtod alone
// would also take "0x10" (16), "inf", "nan" and "1e".
bool parse_real(const std::string& s, double& out) {
  const size_t n = s.size();
  size_t k = 0;
  auto digits = [&] {
    const size_t from = k;
    while (k < n && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
    return k - from;
  };
  if (k < n && (s[k] == '+' || s[k] == '-')) ++k;
  size_t mantissa = digits();
  if (k < n && s[k] == '.') {
    ++k;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  std::string text = s.substr(0, k);
  if (k < n) {
    const char c = s[k];
    if (c == 'e' || c == 'E' || c == 'd' || c == 'D')
      ++k;
    else if (c != '+' && c != '-')
      return false;
    text += 'e';
    const size_t sign = k;
    if (k < n && (s[k] == '+' || s[k] == '-')) ++k;
    text += s.substr(sign, k - sign);
    const size_t from = k;
    if (digits() == 0 || k != n) return false;
    text += s.substr(from);
  }
  out = std::strtod(text.c_str(), nullptr);
  // Beyond the range of a double: an overflow to inf, or a non-zero value
  // that underflows to 0 or to a subnormal (1e-320), which loses its digits.
  const bool nonzero = text.find_first_of("123456789") < text.find_first_of("eE");
  return std::isfinite(out) && (!nonzero || std::fabs(out) >= std::numeric_limits<double>::min());
}

bool is_blank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// Whether the characters on both sides of the boundary `end` between a
// field from column `first` and the next one (of width `next_width`, 0:
// none) are one value run on across it. Fields may touch (LS-DYNA's *NODE:
// "     1011.0000000000e-03", or "-1.0E+00-2.0E+00"), so a run of characters
// across the boundary is one value wider than its field when the whole run
// reads as one number, unless the left piece is right-justified in its
// field and the right piece fills its own field exactly (the usual
// "%8d%16.9e" of pre-processors), and the right piece does not start with a
// leading zero ("000000e-03" is what a cut leaves, not what a writer writes).
bool runs_on(const std::string& s, size_t first, size_t end, int next_width) {
  if (is_blank(s[end - 1]) || is_blank(s[end])) return false;
  if (next_width == 0) return true;  // past the last field
  size_t r0 = end - 1, r1 = end;
  while (r0 > 0 && !is_blank(s[r0 - 1])) --r0;
  while (r1 < s.size() && !is_blank(s[r1])) ++r1;
  double value = 0.0;
  if (!parse_real(s.substr(r0, r1 - r0), value)) return false;  // two values side by side
  const bool right_justified = r0 > first;
  const size_t next_end = end + static_cast<size_t>(next_width);
  const bool right_fills = r1 >= next_end;  // beyond: the next boundary is checked in turn
  const bool leading_zero =
      s[end] == '0' && end + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[end + 1]));
  return !(right_justified && right_fills && !leading_zero);
}

bool only_blanks(std::string_view s) {
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

std::string Where::prefix() const {
  std::string s = file;
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
  }
  if (!keyword.empty()) {
    s += ": *";
    s += keyword;
  }
  s += ": ";
  return s;
}

namespace {

// The keyword state machine shared by the streaming reader and split_keywords.
// `include` (may be empty: *INCLUDE is then a block like any other) reads the
// file a card of an *INCLUDE names, given the card.
class Splitter {
 public:
  using Include = std::function<void(const Card& card)>;
  Splitter(KeywordSink& sink, const std::string* file, Include include = {})
      : sink_(sink), file_(file), include_(std::move(include)) {}

  // Returns false after *END.
  bool line(std::string_view line) {
    ++line_no_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty() && line[0] == '$') return true;
    if (!line.empty() && line[0] == '*') {
      finish();
      std::string name = trim(line.substr(1));
      const size_t sp = name.find_first_of(" \t");
      if (sp != std::string::npos) name.resize(sp);  // *KEYWORD 100m and the like
      std::transform(name.begin(), name.end(), name.begin(),
                     [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
      if (name == "END") return false;
      if (include_ && name.rfind("INCLUDE_", 0) == 0)
        throw Error(Status::InvalidInput, Where{*file_, name, line_no_}.prefix() +
                                              "not supported (its files would be read without their "
                                              "path, transformation or offsets); use *INCLUDE");
      including_ = include_ && name == "INCLUDE";
      if (including_) return true;  // its cards name files, read in its place
      open_ = true;
      block_ = {name, line_no_, {}, file_};
      streamed_ = sink_.streams(name);
      return true;
    }
    if (including_) {
      if (!only_blanks(line)) include_({line_no_, trim(line)});
      return true;
    }
    if (!open_) return true;  // text before the first keyword
    // A blank line is a card of defaults, as in LS-DYNA (a blank *PART
    // heading, say); blank lines just before the next keyword are spacing.
    if (only_blanks(line)) {
      ++pending_blank_;
      return true;
    }
    flush_blanks();
    deliver({line_no_, std::string(line)});
    return true;
  }

  void finish() {
    including_ = false;
    if (!open_) return;
    pending_blank_ = 0;
    sink_.block(block_);
    open_ = false;
  }

 private:
  void deliver(Card card) {
    if (streamed_)
      sink_.card(block_, card);
    else
      block_.cards.push_back(std::move(card));
  }
  void flush_blanks() {
    for (int k = pending_blank_; k > 0; --k) deliver({line_no_ - k, std::string()});
    pending_blank_ = 0;
  }

  KeywordSink& sink_;
  const std::string* file_;
  Include include_;
  KeywordBlock block_;
  int line_no_ = 0;
  int pending_blank_ = 0;
  bool open_ = false;
  bool streamed_ = false;
  bool including_ = false;  // inside an *INCLUDE's cards
};

// Buffers every block (split_keywords).
class Collect : public KeywordSink {
 public:
  bool streams(const std::string&) const override { return false; }
  void card(const KeywordBlock&, const Card&) override {}
  void block(const KeywordBlock& b) override { blocks.push_back(b); }
  std::vector<KeywordBlock> blocks;
};

}  // namespace

namespace {

// One line of at most kMaxLineLength characters (without the newline);
// false at the end of the input. A longer line, or a NUL byte, is not a
// keyword deck (/dev/zero, a binary file): refused before it fills memory.
bool bounded_line(std::istream& in, std::string& line, int line_no, const std::string& file) {
  line.clear();
  std::streambuf* buf = in.rdbuf();
  if (!buf) return false;
  while (true) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return !line.empty();
    }
    if (c == '\n') return true;
    if (c == '\0')
      throw Error(Status::InvalidInput,
                  Where{file, "", line_no}.prefix() + "a NUL byte: this is not a keyword deck (a text file)");
    if (line.size() >= kMaxLineLength)
      throw Error(Status::InvalidInput, Where{file, "", line_no}.prefix() + "a line longer than " +
                                            std::to_string(kMaxLineLength) +
                                            " characters: this is not a keyword deck");
    line.push_back(static_cast<char>(c));
  }
}

}  // namespace

namespace {

// Reads one file of a deck (the deck itself or an included one) into the
// sink; `chain` holds the files that include it, outermost first; the lines
// read go to `capture` too (when given), as the reader took them.
void read_file(std::istream& in, KeywordSink& sink, const std::string* file, std::vector<std::string>& chain,
               std::string* capture) {
  namespace fs = std::filesystem;
  auto include = [&](const Card& card) {
    const Where here{*file, "INCLUDE", card.line};
    if (static_cast<int>(chain.size()) >= kMaxIncludeDepth)
      throw Error(Status::InvalidInput,
                  here.prefix() + "includes nest deeper than " + std::to_string(kMaxIncludeDepth) + " files");
    fs::path path(card.text);
    if (path.is_relative()) path = fs::path(*file).parent_path() / path;
    std::error_code ec;
    const std::string key = fs::weakly_canonical(path, ec).string();
    for (const std::string& outer : chain)
      if (outer == key) {
        std::string loop;
        for (const std::string& f : chain) loop += f + " -> ";
        throw Error(Status::InvalidInput,
                    here.prefix() + "'" + card.text + "' includes itself (" + loop + key + ")");
      }
    // Only a regular file: a FIFO or a device (/dev/stdin) could block
    // forever, and so could some files of the kernel's (/proc/kmsg).
    const bool kernel =
        key.rfind("/proc/", 0) == 0 || key.rfind("/sys/", 0) == 0 || key.rfind("/dev/", 0) == 0;
    if (kernel || (fs::exists(path, ec) && !fs::is_regular_file(path, ec)))
      throw Error(Status::InvalidInput, here.prefix() + "'" + card.text + "' is not a regular file");
    const std::string name = path.lexically_normal().string();
    // From the texts a restart serves (a checkpoint's), or from the disk,
    // kept for a checkpoint.
    const world::DeckSource* served = nullptr;
    if (sink.serve)
      for (const world::DeckSource& s : *sink.serve)
        if (s.path == name) served = &s;
    if (sink.serve && !served)
      throw Error(Status::IoError,
                  here.prefix() + "'" + card.text + "' (" + name + ") is not among the deck's files");
    chain.push_back(key);
    if (served) {
      std::istringstream text(served->text);
      read_file(text, sink, sink.keep_file_name(name), chain, nullptr);
    } else {
      std::ifstream included(path, std::ios::binary);
      if (!included)
        throw Error(Status::IoError, here.prefix() + "cannot open '" + card.text + "' (looked for " +
                                         path.string() + ", relative to the including file)");
      std::string text;
      read_file(included, sink, sink.keep_file_name(name), chain, &text);
      if (included.bad()) throw Error(Status::IoError, path.string() + ": read error");
      sink.included.push_back({name, std::move(text)});
    }
    chain.pop_back();
  };
  Splitter split(sink, file, include);
  std::string line;
  for (int line_no = 1; bounded_line(in, line, line_no, *file); ++line_no) {
    if (capture) {
      capture->append(line);
      capture->push_back('\n');
    }
    if (!split.line(line)) return;
  }
  split.finish();
}

}  // namespace

void read_keywords(std::istream& in, KeywordSink& sink, const std::string& file, std::string* capture) {
  const std::string* name = sink.keep_file_name(file);
  std::error_code ec;
  std::vector<std::string> chain = {std::filesystem::weakly_canonical(file, ec).string()};
  read_file(in, sink, name, chain, capture);
}

std::vector<KeywordBlock> split_keywords(std::string_view text) {
  Collect collect;
  Splitter split(collect, nullptr);
  size_t pos = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    if (!split.line(text.substr(pos, eol - pos))) return std::move(collect.blocks);
    pos = eol + 1;
  }
  split.finish();
  return std::move(collect.blocks);
}

CardFields::CardFields(const Card& card, const std::vector<Field>& layout, Where where)
    : layout_(layout), where_(std::move(where)) {
  where_.line = card.line;
  const std::string& s = card.text;
  if (s.find(',') != std::string::npos) {
    size_t a = 0;
    while (true) {
      const size_t b = s.find(',', a);
      values_.push_back(
          trim(std::string_view(s).substr(a, b == std::string::npos ? std::string::npos : b - a)));
      if (b == std::string::npos) break;
      a = b + 1;
    }
  } else {
    // Fixed columns. A value wider than its field ("1.600000000e-03" in a
    // field of 10) would be cut silently (LS-DYNA's reader reads 1.6
    // there): refused, as is text past the last column.
    size_t a = 0;
    for (size_t k = 0; k < layout.size(); ++k) {
      const size_t w = static_cast<size_t>(layout[k].width);
      values_.push_back(a < s.size() ? trim(std::string_view(s).substr(a, w)) : std::string());
      const size_t end = a + w;  // the first column after the field
      if (end < s.size() && runs_on(s, a, end, k + 1 < layout.size() ? layout[k + 1].width : 0))
        columns_overrun(k, a, end, k + 1 < layout.size() ? layout[k + 1].name : nullptr);
      a = end;
    }
    if (a < s.size() && !only_blanks(std::string_view(s).substr(a)))
      throw Error(Status::InvalidInput, where_.prefix() + "text '" + trim(std::string_view(s).substr(a)) +
                                            "' past the last field (" + layout.back().name +
                                            ", which ends at column " + std::to_string(a) +
                                            "); separate the fields with commas for free format");
  }
  if (values_.size() > layout.size()) {
    // Extra free-format fields beyond the layout are an error only if not blank.
    for (size_t k = layout.size(); k < values_.size(); ++k)
      if (!values_[k].empty())
        throw Error(Status::InvalidInput, where_.prefix() + "card has " + std::to_string(values_.size()) +
                                              " fields, at most " + std::to_string(layout.size()) +
                                              " expected");
  }
  values_.resize(layout.size());
}

void CardFields::columns_overrun(size_t k, size_t first, size_t end, const char* next) const {
  std::string msg = where_.prefix() + "field " + layout_[k].name + " (columns " + std::to_string(first + 1) +
                    "-" + std::to_string(end) + ") runs on into column " + std::to_string(end + 1);
  msg += next ? std::string(", the first of field ") + next : std::string(", past the last field");
  msg += ": the value is wider than its column (separate the fields with commas for free format)";
  throw Error(Status::InvalidInput, msg);
}

bool CardFields::blank(size_t k) const { return values_[k].empty(); }
std::string CardFields::text(size_t k) const { return values_[k]; }

void CardFields::bad(size_t k, const char* what) const {
  throw Error(Status::InvalidInput,
              where_.prefix() + "field " + layout_[k].name + " = '" + values_[k] + "' is not " + what);
}

double CardFields::real(size_t k, double fallback) const {
  if (values_[k].empty()) return fallback;
  double v = 0.0;
  if (!parse_real(values_[k], v)) bad(k, "a number within the range of a double");
  return v;
}

int64_t CardFields::integer(size_t k, int64_t fallback) const {
  if (values_[k].empty()) return fallback;
  const char* begin = values_[k].c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(begin, &end, 10);
  if (end != begin && *end == '\0' && errno == 0) return v;
  // "4." or "4.0" in an integer field, as some pre-processors write
  double d = 0.0;
  if (parse_real(values_[k], d) && d == std::floor(d) && std::fabs(d) < 9e15) return static_cast<int64_t>(d);
  bad(k, "an integer");
}

}  // namespace demfem::io
