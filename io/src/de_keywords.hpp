#pragma once
// The DEM's keywords: *MAT_ELASTIC, *CONTROL_DISCRETE_ELEMENT,
// *DEMFEM_DE_MODEL, *DEMFEM_DE_PAIR, *RIGIDWALL_PLANAR, *DEMFEM_DOMAIN and the
// streamed *ELEMENT_DISCRETE_SPHERE(_VOLUME) cards, read into the DEM model;
// the spheres, walls and pairs are resolved once the nodes, parts and sets
// of the whole deck are known. The fields are in docs/keywords.md.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"
#include "fem_keywords.hpp"
#include "keyword_family.hpp"

namespace demfem::io {

// What the rest of the deck resolved, lent to DeKeywords::build().
struct DemView {
  const std::vector<NodeCard>& nodes;                        // sorted by id, unique
  const std::vector<PartCard>& shell_parts;                  // parts whose SECID is a *SECTION_SHELL
  const std::map<int64_t, std::vector<int64_t>>& node_sets;  // *SET_NODE_LIST, sorted ids
};

class DeKeywords : public KeywordFamily {
 public:
  DeKeywords(std::string file, Model& model) : KeywordFamily(std::move(file)), model_(model) {}
  bool read(const KeywordBlock& b) override;
  static bool streams(const std::string& k) {
    return k == "ELEMENT_DISCRETE_SPHERE" || k == "ELEMENT_DISCRETE_SPHERE_VOLUME";
  }
  void sphere_card(const KeywordBlock& b, const Card& c);

  // The spheres (in the order of their cards, masses from the materials), the
  // walls' node sets and the pairs' parts; the model's parts must be
  // resolved. `index_of`: (node id, sphere index), sorted by id.
  void build(const DemView& in, Particles& spheres, std::vector<std::pair<int64_t, uint32_t>>& index_of);

 private:
  // Compact records of the cards that come by the million (no strings).
  struct SphereCard {
    int64_t nid, pid;
    double mass, inertia, radius;
    int line;
    const std::string* file;
    bool volume;
  };
  struct WallCard {
    PlanarWall wall;
    int64_t nsid;
    Where where;
  };
  struct PairCard {
    DePair pair;  // parts unresolved
    int64_t pid_i, pid_j;
    Where where;
  };
  void material(const KeywordBlock& b, bool titled);
  void de_control(const KeywordBlock& b);
  void de_model(const KeywordBlock& b);
  void pairs(const KeywordBlock& b);
  void wall(const KeywordBlock& b, bool with_id);
  void domain(const KeywordBlock& b);
  void build_spheres(const DemView& in, Particles& p, std::vector<std::pair<int64_t, uint32_t>>& index_of);
  // The index of sphere part `pid`, or an error: "<subject> is not defined".
  int32_t sphere_part(int64_t pid, const DemView& in, const Where& w, const std::string& subject) const;

  Model& model_;
  std::vector<SphereCard> sphere_cards_;
  std::vector<WallCard> wall_cards_;
  std::vector<PairCard> pair_cards_;
};

}  // namespace demfem::io
