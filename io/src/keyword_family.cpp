#include "keyword_family.hpp"

namespace demfem::io {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void KeywordFamily::fail(const Where& w, const std::string& msg) const {
  throw Error(Status::InvalidInput, w.prefix() + msg);
}

void KeywordFamily::need_cards(const KeywordBlock& b, size_t n) const {
  if (b.cards.size() < n)
    fail(at(b, b.line), "expects " + std::to_string(n) + " card(s), found " + std::to_string(b.cards.size()));
}

void KeywordFamily::at_most_cards(const KeywordBlock& b, size_t n) const {
  if (b.cards.size() > n) fail(at(b, b.cards[n].line), "unexpected extra card");
}

int KeywordFamily::curve_index(const std::vector<Curve>& curves, int64_t lcid, const Where& w,
                               const std::string& context) const {
  for (size_t k = 0; k < curves.size(); ++k)
    if (curves[k].id == lcid) return static_cast<int>(k);
  fail(w, context + "curve " + str(lcid) + " is not defined (*DEFINE_CURVE)");
}

}  // namespace demfem::io
