#pragma once
// A family of keywords read by one object (the run controls, the DEM, the FE
// structures, the couplings, the sources, the bonds): a table of {keyword,
// handler}, and the helpers every family shares, written once here.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "demfem/base/curve.hpp"
#include "demfem/base/rules.hpp"
#include "demfem/base/status.hpp"
#include "demfem/io/keyword_reader.hpp"

namespace demfem::io {

using Layout = std::vector<Field>;

bool ends_with(const std::string& s, const std::string& tail);
inline std::string str(int64_t v) { return std::to_string(v); }

class KeywordFamily {
 public:
  explicit KeywordFamily(std::string file) : file_(std::move(file)) {}
  virtual ~KeywordFamily() = default;
  KeywordFamily(const KeywordFamily&) = delete;
  KeywordFamily& operator=(const KeywordFamily&) = delete;

  // Reads a whole keyword if it is one of the family's (false otherwise).
  // Throws demfem::Error naming file, line, keyword and field.
  virtual bool read(const KeywordBlock& b) = 0;

 protected:
  // One row of a family's table: the keyword and the member that reads it
  // (a captureless lambda, which may pass a variant: _TITLE, _SET, ...).
  template <class F>
  struct KeywordEntry {
    const char* name;
    void (*read)(F& family, const KeywordBlock& b);
  };
  template <class F>
  static bool dispatch(F& family, const std::vector<KeywordEntry<F>>& table, const KeywordBlock& b) {
    for (const KeywordEntry<F>& e : table)
      if (b.name == e.name) {
        e.read(family, b);
        return true;
      }
    return false;
  }

  // The file a block was read from (the deck, or a file it *INCLUDEs).
  const std::string& file_of(const KeywordBlock& b) const { return b.file ? *b.file : file_; }
  Where at(const KeywordBlock& b, int line) const { return {file_of(b), b.name, line}; }
  // The same as a pointer that outlives the block (for compact records).
  const std::string* file_ptr(const KeywordBlock& b) const { return b.file ? b.file : &file_; }
  [[noreturn]] void fail(const Where& w, const std::string& msg) const;
  // "expects n card(s), found m"; "unexpected extra card".
  void need_cards(const KeywordBlock& b, size_t n) const;
  void at_most_cards(const KeywordBlock& b, size_t n) const;
  CardFields fields(const KeywordBlock& b, size_t k, const Layout& layout) const {
    return CardFields(b.cards[k], layout, at(b, b.cards[k].line));
  }
  // A definition's broken rule, said where its card is: "[context]field
  // NDAMP must lie in [0, 1]".
  void check(const Where& w, const FieldCheck& e, const std::string& context = "") const {
    if (e) fail(w, context + "field " + e->field + " " + e->rule);
  }
  // The index of curve `lcid` among the deck's curves, or an error.
  int curve_index(const std::vector<Curve>& curves, int64_t lcid, const Where& w,
                  const std::string& context = "") const;

  std::string file_;
};

}  // namespace demfem::io
