// Checks the rules of io/src/keyword_reader.cpp against silent misreads: a
// value wider than its fixed column, text past the last column, numbers
// strtod takes but a deck never means (0x10, inf), and input that is not a
// deck at all (a NUL byte, a line without end: /dev/zero).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "demfem/io/deck.hpp"
#include "demfem/io/keyword_reader.hpp"
#include "support/thrown.hpp"

namespace demfem::io {
namespace {

const std::vector<Field> kTen = {{"ENDTIM", 10}, {"ENDCYC", 10}, {"DTMIN", 10}, {"ENDENG", 10}};
const std::vector<Field> kNode = {{"NID", 8}, {"X", 16}, {"Y", 16}, {"Z", 16}};

CardFields card(const std::string& text, const std::vector<Field>& layout) {
  return CardFields(Card{7, text}, layout, Where{"run.k", "CONTROL_TERMINATION", 0});
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

template <class F>
std::string error_of(F f) {
  return test::thrown_message(f);
}

// The case that ran 1000 times longer: ENDTIM 1.600000000e-03 in its field
// of 10 was read as 1.6.
TEST(KeywordColumns, ValueWiderThanItsFieldIsRefusedNamingFieldAndColumns) {
  const std::string msg = error_of([] { card("1.600000000e-03", kTen); });
  EXPECT_TRUE(
      contains(msg, "run.k:7: *CONTROL_TERMINATION: field ENDTIM (columns 1-10) runs on into column 11"))
      << msg;
  EXPECT_TRUE(contains(msg, "the first of field ENDCYC")) << msg;
  EXPECT_TRUE(contains(msg, "commas for free format")) << msg;
  // right-justified, it runs on just the same
  EXPECT_TRUE(contains(error_of([] { card("  1.600000000e-03", kTen); }), "field ENDTIM"));
  // in the second field
  EXPECT_TRUE(
      contains(error_of([] { card("       1.0 2.50000000001", kTen); }), "field ENDCYC (columns 11-20)"));
}

TEST(KeywordColumns, NodeCoordinateOf18CharactersIsRefused) {
  // X = 0.1000000000000001 (18 characters): cut, X was 0.1 and Y 1.
  const std::string msg = error_of([] { card("       10.1000000000000001             0.0", kNode); });
  EXPECT_TRUE(contains(msg, "field X (columns 9-24) runs on into column 25")) << msg;
}

TEST(KeywordColumns, TextPastTheLastFieldIsRefused) {
  const std::string line = "       1.0       2.0       3.0       4.0   5.0";
  EXPECT_TRUE(contains(error_of([&] { card(line, kTen); }), "text '5.0' past the last field (ENDENG"));
  EXPECT_TRUE(contains(error_of([] { card("       1.0       2.0       3.0       4.05", kTen); }),
                       "field ENDENG (columns 31-40) runs on into column 41, past the last field"));
  // blanks (and a carriage return) past it are nothing
  EXPECT_DOUBLE_EQ(card("       1.0       2.0       3.0       4.0      \r", kTen).real(3), 4.0);
}

// Pre-processors write fields that touch: a right-justified id followed by
// a coordinate that fills its 16 columns, negative numbers side by side,
// values that fill their fields exactly. These read as they always did.
TEST(KeywordColumns, TouchingFieldsAsPreProcessorsWriteThemAreRead) {
  const CardFields a = card("     1011.0000000000e-03             2.5", kNode);
  EXPECT_EQ(a.integer(0), 101);
  EXPECT_DOUBLE_EQ(a.real(1), 1e-3);
  EXPECT_DOUBLE_EQ(a.real(2), 2.5);
  const CardFields b = card("   12345-1.234567890E+00-2.345678901E+00 3.456789012E+00", kNode);
  EXPECT_EQ(b.integer(0), 12345);
  EXPECT_DOUBLE_EQ(b.real(1), -1.23456789);
  EXPECT_DOUBLE_EQ(b.real(2), -2.345678901);
  EXPECT_DOUBLE_EQ(b.real(3), 3.456789012);
  const CardFields c = card("1.0000e-032.0000e-03-3.000e-03", kTen);
  EXPECT_DOUBLE_EQ(c.real(0), 1e-3);
  EXPECT_DOUBLE_EQ(c.real(1), 2e-3);
  EXPECT_DOUBLE_EQ(c.real(2), -3e-3);
  // what a cut leaves ("000000e-03") is not what a writer writes
  EXPECT_TRUE(contains(error_of([] { card(" 1.6000000000000e-03", kTen); }), "field ENDTIM"));
}

TEST(KeywordColumns, OnlyDecimalNumbersAreNumbers) {
  for (const char* bad : {"0x10", "0X1p3", "inf", "nan", "infinity", "1e", "1.5e+", ".", "+", "1_0"}) {
    const std::string text = std::string(bad) + ",";
    EXPECT_TRUE(contains(error_of([&] { card(text, kTen).real(0); }), "field ENDTIM")) << bad;
    EXPECT_TRUE(contains(error_of([&] { card(text, kTen).integer(0); }), "field ENDTIM")) << bad;
  }
  const CardFields f = card("+.5,5.,1.5d-3,-2.5D+2", kTen);
  EXPECT_DOUBLE_EQ(f.real(0), 0.5);
  EXPECT_DOUBLE_EQ(f.real(1), 5.0);
  EXPECT_DOUBLE_EQ(f.real(2), 1.5e-3);  // Fortran's D exponent
  EXPECT_DOUBLE_EQ(f.real(3), -250.0);
}

struct Sink : KeywordSink {
  bool streams(const std::string&) const override { return false; }
  void card(const KeywordBlock&, const Card&) override {}
  void block(const KeywordBlock& b) override { names.push_back(b.name); }
  std::vector<std::string> names;
};

TEST(KeywordColumns, NulByteOrEndlessLineIsNotADeck) {
  Sink sink;
  std::istringstream nul(std::string("*KEYWORD\n*PART\nab\0cd\n", 21));
  EXPECT_TRUE(contains(error_of([&] { read_keywords(nul, sink, "bin.k"); }), "bin.k:3: a NUL byte"));
  std::istringstream endless("*KEYWORD\n" + std::string(kMaxLineLength + 1, '1'));
  EXPECT_TRUE(contains(error_of([&] { read_keywords(endless, sink, "long.k"); }),
                       "long.k:2: a line longer than 65536 characters"));
  // A last line without its newline is still read.
  std::istringstream last("*KEYWORD\n*PART");
  Sink ok;
  read_keywords(last, ok, "ok.k");
  EXPECT_EQ(ok.names, (std::vector<std::string>{"KEYWORD", "PART"}));
}

// It used to never return (a line without end fills memory).
TEST(KeywordColumns, DevZeroIsRefusedAtOnce) {
  const std::string msg = error_of([] { read_deck("/dev/zero"); });
  EXPECT_TRUE(contains(msg, "/dev/zero:1: a NUL byte")) << msg;
}

}  // namespace
}  // namespace demfem::io
