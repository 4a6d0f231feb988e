#pragma once
// Reads LS-DYNA keyword text into blocks of cards: `*KEYWORD` lines open a
// block, `$` lines are comments, every other line is a card. Fields are
// fixed-width (the widths are the keyword's) or comma-separated when the card
// holds a comma (free format).
#include <cstdint>
#include <deque>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/world/deck_source.hpp"

namespace demfem::io {

struct Card {
  int line = 0;
  std::string text;
};

struct KeywordBlock {
  std::string name;  // upper case, without the '*'
  int line = 0;
  std::vector<Card> cards;
  // The file it was read from (a deck or one it *INCLUDEs), kept by the
  // sink; nullptr: the text given to split_keywords.
  const std::string* file = nullptr;
};

// Where an error is: file, line and keyword, as the message prefix.
struct Where {
  std::string file;
  std::string keyword;
  int line = 0;
  std::string prefix() const;
};

// Receives the keyword blocks of a deck. A keyword whose streams() is true
// has its cards delivered one at a time through card() (so that a million
// *NODE cards are never held at once), then block() with no cards; every
// other keyword arrives whole through block().
class KeywordSink {
 public:
  virtual ~KeywordSink() = default;
  virtual bool streams(const std::string& keyword) const = 0;
  virtual void card(const KeywordBlock& block, const Card& card) = 0;
  virtual void block(const KeywordBlock& block) = 0;
  // The name of a file read into the sink, kept as long as the sink lives
  // (the blocks and what is built from them point to it).
  const std::string* keep_file_name(std::string name) {
    files_.push_back(std::move(name));
    return &files_.back();
  }
  // The text of every file an *INCLUDE read, by its name as the reader
  // resolved it (a checkpoint keeps them so a restart needs no file), and,
  // when `serve` is set, the texts an *INCLUDE takes instead of the disk's.
  std::vector<world::DeckSource> included;
  const std::vector<world::DeckSource>* serve = nullptr;

 private:
  std::deque<std::string> files_;
};

// Reads a deck line by line; stops at *END. Blank lines inside a keyword are
// blank cards (their fields take the defaults); blank lines before the next
// keyword are spacing and dropped. A line over kMaxLineLength characters or
// a NUL byte is refused (`file` names it in the message).
//
// *INCLUDE, card FILENAME (one file per card): the file's keywords are read
// there, as if they stood in its place; a relative name is taken from the
// directory of the file that includes it. Includes nest up to
// kMaxIncludeDepth; a file that includes itself, directly or not, or one
// that cannot be opened is refused naming the *INCLUDE's file and line. An
// *END ends the file it is in. Errors inside an included file name that
// file and its own line (KeywordBlock::file).
inline constexpr size_t kMaxLineLength = 65536;
inline constexpr int kMaxIncludeDepth = 16;
// The lines read from `in` itself go to `capture` too (when given).
void read_keywords(std::istream& in, KeywordSink& sink, const std::string& file = {},
                   std::string* capture = nullptr);

// The same for text in memory, every block buffered.
std::vector<KeywordBlock> split_keywords(std::string_view text);

// One field of a card layout.
struct Field {
  const char* name;
  int width;
};

// The fields of one card, split by a layout: at commas when the card has
// one (free format), else at the layout's columns, where a value that runs
// on into the next field's columns, or text past the last field, is refused.
class CardFields {
 public:
  CardFields(const Card& card, const std::vector<Field>& layout, Where where);
  // Blank fields give the default; a malformed number throws naming the field.
  double real(size_t k, double fallback = 0.0) const;
  int64_t integer(size_t k, int64_t fallback = 0) const;
  std::string text(size_t k) const;
  bool blank(size_t k) const;

 private:
  [[noreturn]] void bad(size_t k, const char* what) const;
  [[noreturn]] void columns_overrun(size_t k, size_t first, size_t end, const char* next) const;
  std::vector<std::string> values_;
  const std::vector<Field>& layout_;
  Where where_;
};

}  // namespace demfem::io
