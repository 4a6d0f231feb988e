#pragma once
// *DEFINE_DE_TO_SURFACE_COUPLING and *DEMFEM_SERVO (the force a servo
// follows is the couplings'): their cards are read as they come and
// resolved into coupling::CouplingDefinition once the spheres, the FE parts,
// the sets and the curves of the whole deck are known. The accepted fields
// are documented in docs/keywords.md.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "demfem/base/curve.hpp"
#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"
#include "demfem/coupling/definition.hpp"
#include "demfem/fem/model.hpp"
#include "demfem/io/keyword_reader.hpp"
#include "demfem/world/servo.hpp"
#include "fem_keywords.hpp"
#include "keyword_family.hpp"

namespace demfem::io {

// What the rest of the deck resolved, lent to CouplingKeywords::build().
struct CouplingView {
  const std::vector<NodeCard>& nodes;                        // sorted by id, unique
  const std::vector<std::pair<int64_t, uint32_t>>& spheres;  // (node id, sphere index), sorted by id
  const Particles& particles;                                // WorldModel::spheres
  const std::vector<Part>& sphere_parts;                     // WorldModel::dem.parts
  const std::vector<Curve>& curves;                          // WorldModel::loading.curves
  const std::map<int64_t, std::vector<int64_t>>& node_sets;  // *SET_NODE_LIST, sorted ids
  const std::map<int64_t, std::vector<int64_t>>& part_sets;  // *SET_PART_LIST, sorted unique ids
  const fem::Model& fem;                                     // WorldModel::fem, its parts resolved
};

class CouplingKeywords : public KeywordFamily {
 public:
  explicit CouplingKeywords(std::string file) : KeywordFamily(std::move(file)) {}
  bool read(const KeywordBlock& b) override;  // one keyword: one coupling

  // The couplings in deck order, their spheres, surface parts and curves
  // resolved. Throws demfem::Error (InvalidInput) naming file, line, keyword
  // and field.
  std::vector<coupling::CouplingDefinition> build(const CouplingView& in,
                                                  std::vector<std::string>& warnings) const;
  // *DEMFEM_SERVO: their parts and curves resolved.
  std::vector<world::ServoDefinition> build_servos(const CouplingView& in) const;

 private:
  struct Entry {
    coupling::CouplingDefinition def;  // the fields; ids not yet resolved
    int64_t lcv[3];                    // LCVX, LCVY, LCVZ curve ids (0: none)
    Where card1, card2;
  };

  struct ServoEntry {
    world::ServoDefinition def;  // the fields; part and curve not yet resolved
    int64_t lcid;
    Where where;
  };

  void coupling(const KeywordBlock& b, size_t first);
  void servo(const KeywordBlock& b);

  std::vector<Entry> entries_;
  std::vector<ServoEntry> servos_;
};

}  // namespace demfem::io
