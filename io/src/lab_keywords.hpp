#pragma once
// The soil laboratory's preparation and volume keywords: *DEMFEM_GENERATE
// (spheres placed at random in a region), *DEMFEM_RADIUS_EXPANSION (grown to
// a solid fraction or a stress), *DEMFEM_MEASURE_VOLUME (the volume a closed
// FE surface encloses). Read as they come, resolved once the parts,
// materials, measurement regions and nodes of the whole deck are known.
// The fields are in docs/keywords.md.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "demfem/core/packing.hpp"
#include "demfem/world/world_model.hpp"
#include "keyword_family.hpp"

namespace demfem::io {

class LabKeywords : public KeywordFamily {
 public:
  explicit LabKeywords(std::string file) : KeywordFamily(std::move(file)) {}
  bool read(const KeywordBlock& b) override;

  // Appends the generated spheres to model.spheres (ids from first_id on)
  // and to index_of (node id, sphere index), sets model.expansion; returns
  // the id after the last generated one. Throws demfem::Error naming file,
  // line, keyword and field.
  int64_t build(world::WorldModel& model, int64_t first_id,
                std::vector<std::pair<int64_t, uint32_t>>& index_of) const;
  // *DEMFEM_MEASURE_VOLUME: its part set resolved into FE part indices (the
  // FE parts must be resolved).
  void build_volumes(world::WorldModel& model,
                     const std::map<int64_t, std::vector<int64_t>>& part_sets) const;

 private:
  struct GenerateCard {
    SphereGeneration g;
    int64_t pid = 0, rid = 0;
    Where where;
  };
  void generate(const KeywordBlock& b);
  void expansion(const KeywordBlock& b);
  void volume(const KeywordBlock& b);
  struct VolumeCard {
    world::VolumeMeasure v;
    int64_t psid = 0;
    Where where;
  };
  std::vector<VolumeCard> volumes_;

  std::vector<GenerateCard> generations_;
  world::RadiusExpansion expansion_;
  Where expansion_where_;
};

}  // namespace demfem::io
