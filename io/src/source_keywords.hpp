#pragma once
// Particle sources and sinks: *DEFINE_DE_INJECTION, *DEFINE_DE_ACTIVE_REGION
// and the *DEFINE_BOX it names. Read as they come, resolved into the model
// once the parts and boxes of the whole deck are known. The accepted fields
// are documented in docs/keywords.md.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "demfem/core/model.hpp"
#include "demfem/io/keyword_reader.hpp"
#include "keyword_family.hpp"

namespace demfem::io {

class SourceKeywords : public KeywordFamily {
 public:
  explicit SourceKeywords(std::string file) : KeywordFamily(std::move(file)) {}
  bool read(const KeywordBlock& b) override;

  // Fills model.injections and model.active_region (the sphere parts must be
  // resolved). Throws demfem::Error (InvalidInput) naming file, line, keyword.
  void build(Model& model) const;

 private:
  struct InjectionCard {
    Injection injection;
    int64_t pid = 0;
    Where where;
  };
  struct Box {
    Vec3 lo, hi;
  };
  struct RegionCard {
    int64_t box = 0;
    Vec3 margin;
    Where where;
  };
  void injection(const KeywordBlock& b, size_t first);
  void region(const KeywordBlock& b, size_t first);
  void box(const KeywordBlock& b, size_t first);

  std::vector<InjectionCard> injections_;
  std::vector<RegionCard> regions_;
  std::map<int64_t, Box> boxes_;
};

}  // namespace demfem::io
