#pragma once
// *DEFINE_DE_BOND: read as it comes, resolved into Model::bonds once the
// sets and parts of the whole deck are known. The accepted fields are
// documented in docs/keywords.md.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "demfem/core/model.hpp"
#include "demfem/io/keyword_reader.hpp"

namespace demfem::io {

class BondKeywords {
 public:
  explicit BondKeywords(std::string file) : file_(std::move(file)) {}

  static bool reads(const std::string& keyword);
  void block(const KeywordBlock& b);

  // Fills model.bonds (the sphere parts must be resolved). Throws
  // demfem::Error (InvalidInput) naming file, line, keyword and field.
  void build(Model& model, const std::map<int64_t, std::vector<int64_t>>& node_sets,
             const std::map<int64_t, std::vector<int64_t>>& part_sets) const;

 private:
  struct Entry {
    BondDefinition def;
    int64_t sid = 0;
    int stype = 0;
    Where where;
  };
  [[noreturn]] void fail(const Where& w, const std::string& msg) const;

  std::string file_;
  std::vector<Entry> entries_;
};

}  // namespace demfem::io
