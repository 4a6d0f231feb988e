// Checks io/src/keyword_reader.cpp: splitting a deck into keyword blocks and
// cards, and reading fixed-width and free-format fields.
#include "demfem/io/keyword_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/thrown.hpp"

namespace demfem::io {
namespace {

const std::vector<Field> kTen = {{"A", 10}, {"B", 10}, {"C", 10}, {"D", 10}};
const std::vector<Field> kNodeLike = {{"NID", 8}, {"X", 16}, {"Y", 16}, {"Z", 16}};

CardFields card(const std::string& text, const std::vector<Field>& layout, int line = 4) {
  return CardFields(Card{line, text}, layout, Where{"model.k", "MAT_ELASTIC", 0});
}

// The message of the Error thrown by f, or "" (and a failure) if none.
template <class F>
std::string error_of(F f) {
  return test::thrown_message(f);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(SplitKeywords, BlocksCardsCommentsAndLineNumbers) {
  const std::string text =
      "*KEYWORD\n"                  // 1
      "$ a comment\n"               // 2
      "*node\n"                     // 3: upper-cased
      "$#   nid               x\n"  // 4
      "       1             0.5\n"  // 5
      "\n"                          // 6: a blank card (defaults), as LS-DYNA reads it
      "       2             1.5\n"  // 7
      "   \n"                       // 8: blank before the next keyword: spacing, dropped
      "*PART  extra words\n"        // 9: text after the name dropped
      "title\n"                     // 10
      "*END\n"                      // 11
      "*NODE\n"                     // 12: after *END: ignored
      "       3             9.9\n";
  const std::vector<KeywordBlock> b = split_keywords(text);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].name, "KEYWORD");
  EXPECT_EQ(b[0].line, 1);
  EXPECT_TRUE(b[0].cards.empty());
  EXPECT_EQ(b[1].name, "NODE");
  EXPECT_EQ(b[1].line, 3);
  ASSERT_EQ(b[1].cards.size(), 3u);
  EXPECT_EQ(b[1].cards[0].line, 5);
  EXPECT_EQ(b[1].cards[0].text, "       1             0.5");
  EXPECT_EQ(b[1].cards[1].line, 6);
  EXPECT_EQ(b[1].cards[1].text, "");
  EXPECT_EQ(b[1].cards[2].line, 7);
  EXPECT_EQ(b[2].name, "PART");
  EXPECT_EQ(b[2].line, 9);
  ASSERT_EQ(b[2].cards.size(), 1u);
  EXPECT_EQ(b[2].cards[0].text, "title");
}

TEST(SplitKeywords, CrLfAndNoTrailingNewlineAndLinesBeforeFirstKeyword) {
  const std::string text = "some header text\r\n*NODE\r\n1,2,3,4\r\n*PART\r\nlast";
  const std::vector<KeywordBlock> b = split_keywords(text);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].name, "NODE");
  EXPECT_EQ(b[0].line, 2);
  ASSERT_EQ(b[0].cards.size(), 1u);
  EXPECT_EQ(b[0].cards[0].text, "1,2,3,4");  // the '\r' is dropped
  ASSERT_EQ(b[1].cards.size(), 1u);
  EXPECT_EQ(b[1].cards[0].text, "last");
  EXPECT_EQ(b[1].cards[0].line, 5);
}

TEST(SplitKeywords, EndIsCaseInsensitiveAndStopsEverything) {
  const std::vector<KeywordBlock> b = split_keywords("*NODE\n1\n*end\n*PART\n2\n");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].cards.size(), 1u);
}

TEST(Where, PrefixNamesFileLineAndKeyword) {
  EXPECT_EQ((Where{"a.k", "NODE", 12}.prefix()), "a.k:12: *NODE: ");
  EXPECT_EQ((Where{"a.k", "", 0}.prefix()), "a.k: ");
  EXPECT_EQ((Where{"a.k", "PART", 0}.prefix()), "a.k: *PART: ");
}

TEST(CardFields, FixedTenColumns) {
  //                         |         |         |         |
  const CardFields f = card("       1.0    -2.5e3         7      12.5", kTen);
  EXPECT_DOUBLE_EQ(f.real(0), 1.0);
  EXPECT_DOUBLE_EQ(f.real(1), -2500.0);
  EXPECT_EQ(f.integer(2), 7);
  EXPECT_DOUBLE_EQ(f.real(3), 12.5);
}

TEST(CardFields, FixedWidthFieldsAreColumnsNotWords) {
  // "1.0" in columns 1-3 and "2.0" in columns 11-13: left-justified values
  const CardFields f = card("1.0       2.0", kTen);
  EXPECT_DOUBLE_EQ(f.real(0), 1.0);
  EXPECT_DOUBLE_EQ(f.real(1), 2.0);
  EXPECT_TRUE(f.blank(2));
  EXPECT_TRUE(f.blank(3));
  // a number running on across a column boundary is refused (it was split
  // by the columns, silently), naming the field and the columns
  try {
    card("123456789012345", kTen);
    ADD_FAILURE() << "a value wider than its field was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("field A (columns 1-10) runs on into column 11"), std::string::npos)
        << e.what();
  }
}

TEST(CardFields, MixedWidths) {
  const CardFields f = card("     1011.0000000000e-03             2.5", kNodeLike);
  EXPECT_EQ(f.integer(0), 101);
  EXPECT_DOUBLE_EQ(f.real(1), 1e-3);
  EXPECT_DOUBLE_EQ(f.real(2), 2.5);
  EXPECT_DOUBLE_EQ(f.real(3, -4.0), -4.0);  // past the end of the line: blank
}

TEST(CardFields, CommaFreeFormat) {
  // free format ignores the column widths
  const CardFields f = card("101, 1.0000000000e-3 ,,  -7.5", kNodeLike);
  EXPECT_EQ(f.integer(0), 101);
  EXPECT_DOUBLE_EQ(f.real(1), 1e-3);
  EXPECT_TRUE(f.blank(2));
  EXPECT_DOUBLE_EQ(f.real(2, 3.25), 3.25);
  EXPECT_DOUBLE_EQ(f.real(3), -7.5);
  // fewer values than fields: the rest are blank
  const CardFields g = card("5,6", kTen);
  EXPECT_EQ(g.integer(1), 6);
  EXPECT_TRUE(g.blank(2));
  EXPECT_EQ(g.integer(3, 42), 42);
  // trailing empty values beyond the layout are harmless
  const CardFields h = card("1,2,3,4,,", kTen);
  EXPECT_EQ(h.integer(3), 4);
}

TEST(CardFields, TooManyFreeFormatValues) {
  const std::string msg = error_of([] { card("1,2,3,4,5", kTen, 9); });
  EXPECT_TRUE(contains(msg, "model.k:9")) << msg;
  EXPECT_TRUE(contains(msg, "*MAT_ELASTIC")) << msg;
}

TEST(CardFields, FortranExponentWithoutE) {
  const CardFields f = card("1.5-3,2.0+2,-4.25-1,7-2", kTen);
  EXPECT_DOUBLE_EQ(f.real(0), 1.5e-3);
  EXPECT_DOUBLE_EQ(f.real(1), 200.0);
  EXPECT_DOUBLE_EQ(f.real(2), -0.425);
  EXPECT_DOUBLE_EQ(f.real(3), 0.07);
  const CardFields g = card("   1.5-3              1.0E+1", kTen);
  EXPECT_DOUBLE_EQ(g.real(0), 1.5e-3);
  EXPECT_TRUE(g.blank(1));
  EXPECT_DOUBLE_EQ(g.real(2), 10.0);
}

TEST(CardFields, BlankGivesDefault) {
  const CardFields f = card("                              ", kTen);
  for (size_t k = 0; k < kTen.size(); ++k) EXPECT_TRUE(f.blank(k));
  EXPECT_DOUBLE_EQ(f.real(0, 0.01), 0.01);
  EXPECT_DOUBLE_EQ(f.real(1), 0.0);
  EXPECT_EQ(f.integer(2, -3), -3);
  EXPECT_EQ(f.text(3), "");
}

TEST(CardFields, IntegerWrittenAsReal) {
  const CardFields f = card("4.,4.0,-2", kTen);
  EXPECT_EQ(f.integer(0), 4);
  EXPECT_EQ(f.integer(1), 4);
  EXPECT_EQ(f.integer(2), -2);
  const std::string msg = error_of([] { card("4.5", kTen, 6).integer(0); });
  EXPECT_TRUE(contains(msg, "field A")) << msg;
  EXPECT_TRUE(contains(msg, "model.k:6")) << msg;
}

TEST(CardFields, MalformedNumberNamesFileLineKeywordAndField) {
  const std::string msg = error_of([] { card("       1.0    1.2.3", kTen, 17).real(1); });
  EXPECT_TRUE(contains(msg, "model.k")) << msg;
  EXPECT_TRUE(contains(msg, ":17")) << msg;
  EXPECT_TRUE(contains(msg, "*MAT_ELASTIC")) << msg;
  EXPECT_TRUE(contains(msg, "field B")) << msg;
  EXPECT_TRUE(contains(msg, "1.2.3")) << msg;
  // the same card's other fields read fine
  EXPECT_DOUBLE_EQ(card("       1.0    1.2.3", kTen, 17).real(0), 1.0);
}

TEST(CardFields, NonNumbersAndNonFiniteAreErrors) {
  for (const char* bad : {"abc", "1.0x", "nan", "inf", "-inf", "1e400", "--1", "1.0-"}) {
    const std::string text = std::string("1,") + bad;
    const std::string msg = error_of([&] { card(text, kTen, 3).real(1); });
    EXPECT_TRUE(contains(msg, "field B")) << bad << ": " << msg;
    EXPECT_TRUE(contains(msg, "model.k:3")) << bad << ": " << msg;
  }
  EXPECT_TRUE(contains(error_of([] { card("x7", kTen).integer(0); }), "field A"));
}

TEST(CardFields, TextIsTrimmed) {
  const CardFields f = card("  hello   world", kTen);
  EXPECT_EQ(f.text(0), "hello");
  EXPECT_EQ(f.text(1), "world");
}

}  // namespace
}  // namespace demfem::io
