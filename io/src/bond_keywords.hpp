#pragma once
// *DEFINE_DE_BOND and *DEFINE_DE_HBOND: read as they come, resolved into
// Model::bonds (in deck order) once the sets, parts and FE shells of the
// whole deck are known. The accepted fields are documented in
// docs/keywords.md.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "demfem/core/model.hpp"
#include "demfem/fem/model.hpp"
#include "demfem/io/keyword_reader.hpp"
#include "keyword_family.hpp"

namespace demfem::io {

// The sets a bond definition may name.
struct BondSets {
  const std::map<int64_t, std::vector<int64_t>>& nodes;   // *SET_NODE_LIST
  const std::map<int64_t, std::vector<int64_t>>& parts;   // *SET_PART_LIST
  const std::map<int64_t, std::vector<int64_t>>& shells;  // *SET_SHELL_LIST (PRECRK)
};

class BondKeywords : public KeywordFamily {
 public:
  explicit BondKeywords(std::string file) : KeywordFamily(std::move(file)) {}
  bool read(const KeywordBlock& b) override;

  // Fills model.bonds (the sphere parts must be resolved; `fem`, the built FE
  // model, holds the shells a PRECRK set names). Throws demfem::Error
  // (InvalidInput) naming file, line, keyword and field.
  void build(Model& model, const BondSets& sets, const fem::Model& fem) const;

 private:
  struct Entry {
    BondDefinition def;
    int64_t sid = 0;
    int stype = 0;
    int64_t precrk = 0;  // *DEFINE_DE_HBOND: a shell set, 0: none
    Where where;         // card 1
  };
  // Refuses fewer than `least` or more than `most` cards after `first`.
  void cards(const KeywordBlock& b, size_t first, size_t least, size_t most,
             const std::string& expects) const;
  void bond(const KeywordBlock& b, size_t first);
  void hbond(const KeywordBlock& b, size_t first);
  void spheres(const CardFields& f1, Entry& e) const;  // SID, STYPE, PARALLEL
  void precrack(const Entry& e, const std::map<int64_t, std::vector<int64_t>>& shell_sets,
                const fem::Model& fem, BondDefinition& d) const;

  std::vector<Entry> entries_;
};

}  // namespace demfem::io
