#pragma once
// The FE keywords of a deck (*SECTION_SHELL, *ELEMENT_SHELL, *MAT_RIGID,
// sets, constraints, loads, initial velocities, *DEMFEM_SURFACE_STL, ...). Their cards are read as
// they come (fem_keywords.cpp) and resolved into a fem::Model once the nodes,
// spheres, parts and curves of the whole deck are known (fem_build.cpp). The
// sphere keywords stay in deck.cpp; the records both sides share are here.
// The accepted fields are documented in docs/keywords.md.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "demfem/base/curve.hpp"
#include "demfem/base/vec3.hpp"
#include "demfem/core/material.hpp"
#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"
#include "demfem/fem/model.hpp"
#include "demfem/io/keyword_reader.hpp"
#include "keyword_family.hpp"
#include "stl_reader.hpp"

namespace demfem::io {

// A *NODE card (compact: decks hold millions).
struct NodeCard {
  int64_t nid;
  Vec3 x;
  int line;
  const std::string* file;  // the deck or an included file (KeywordFamily::file_ptr)
};

// An *INITIAL_VELOCITY_NODE card.
struct VelocityCard {
  int64_t nid;
  Vec3 v, w;
  int line;
  const std::string* file;
};

// A *PART or *PART_INERTIA entry.
struct PartCard {
  int64_t pid = 0, secid = 0, mid = 0, hgid = 0;
  Where where;  // its data card
  std::string title;
  bool inertia = false;  // *PART_INERTIA: the fields below were given
  double tm = 0.0;
  Vec3 centre;
  std::array<Vec3, 3> tensor{};  // rows IXX IXY IXZ / IXY IYY IYZ / IXZ IYZ IZZ
  Vec3 vt, vr;                   // initial velocity and angular velocity
};

// What the rest of the deck resolved, lent to FemKeywords::build().
struct DeckView {
  const std::vector<NodeCard>& nodes;                        // sorted by id, unique
  const std::vector<std::pair<int64_t, uint32_t>>& spheres;  // (node id, sphere index), sorted by id
  const std::vector<Material>& elastic;                      // *MAT_ELASTIC (WorldModel::dem.materials)
  const std::vector<Part>& sphere_parts;                     // WorldModel::dem.parts
  const std::vector<Curve>& curves;                          // WorldModel::loading.curves
  const std::map<int64_t, std::vector<int64_t>>& node_sets;  // *SET_NODE_LIST, sorted ids
  const std::vector<PartCard>& shell_parts;                  // parts whose SECID is a *SECTION_SHELL
  const std::vector<VelocityCard>& node_velocities;          // *INITIAL_VELOCITY_NODE
  const std::vector<PartCard>& discrete_parts;               // parts whose SECID is a *SECTION_DISCRETE
};

class FemKeywords : public KeywordFamily {
 public:
  // `sink`: the deck's reader, whose served files (a restart's) an STL
  // file is taken from, and which keeps the STL files read from the disk
  // among the deck's files (KeywordSink::included), for a checkpoint.
  FemKeywords(std::string file, KeywordSink& sink) : KeywordFamily(std::move(file)), sink_(sink) {}

  bool read(const KeywordBlock& b) override;  // a whole keyword
  // The streamed ones (the shells) come card by card, then end.
  static bool streams(const std::string& k) { return k == "ELEMENT_SHELL" || k == "ELEMENT_SHELL_THICKNESS"; }
  void card(const KeywordBlock& b, const Card& c);
  void end_streamed(const KeywordBlock& b);

  // The line of *SECTION_SHELL `secid`, or 0 if there is none.
  int shell_section_line(int64_t secid) const;
  // The line of *SECTION_DISCRETE `secid`, or 0, and where it is (fem_discrete.cpp).
  int discrete_section_line(int64_t secid) const;
  Where discrete_section_where(int64_t secid) const;
  const std::string& shell_section_file(int64_t secid) const;
  // "*MAT_RIGID" or "*MAT_VISCOELASTIC" for a material read here, else "".
  std::string material_keyword(int64_t mid) const;
  // *SET_PART_LIST: set id -> sorted unique part ids.
  const std::map<int64_t, std::vector<int64_t>>& part_sets() const { return part_sets_; }
  // *SET_SHELL_LIST / *SET_SHELL: set id -> sorted unique element ids.
  const std::map<int64_t, std::vector<int64_t>>& shell_sets() const { return shell_sets_; }

  // Fills `out` (nodes, parts, elements, constraints, loads, initial
  // velocities) and the initial velocities of the spheres. Throws
  // demfem::Error (InvalidInput) naming file, line, keyword and id.
  void build(const DeckView& in, fem::Model& out, Particles& spheres, std::vector<std::string>& warnings);

 private:
  struct SectionCard {
    int64_t id;
    fem::Formulation formulation;
    fem::ShellSectionParams params;
    std::array<double, 4> t;
    int line;
    const std::string* file;
  };
  struct HourglassCard {
    int64_t id;
    fem::HourglassControl hg;
    int line;
  };
  struct MaterialCard {
    fem::Material m;
    Where where;
  };
  struct ShellCard {  // compact: decks hold millions
    int64_t eid, pid;
    std::array<int64_t, 4> n;  // n[3] == n[2]: a triangle
    int line;
    const std::string* file;
    int32_t thickness;       // index into shell_thickness_, -1: the section's
    bool thickness_keyword;  // read from *ELEMENT_SHELL_THICKNESS
  };
  struct SegmentSet {
    std::vector<std::array<int64_t, 4>> segments;
    Where where;
  };
  // Node targets: one node (set == false) or a *SET_NODE_LIST.
  struct SpcCard {
    int64_t id;
    bool set;
    unsigned fixed;
    Where where;
  };
  struct PointLoadCard {
    int64_t id;
    bool set;
    int dof;
    int64_t lcid;
    double sf;
    Where where;
  };
  struct PressureCard {
    int64_t ssid;  // > 0: a *SET_SEGMENT, else `n`
    std::array<int64_t, 4> n;
    int64_t lcid;
    double sf, at;
    Where where;
  };
  enum class Target { Node, NodeSet, Rigid };
  struct MotionCard {
    Target target;
    int64_t id;
    int dof, vad;
    int64_t lcid;
    double sf, birth, death;
    Where where;
  };
  struct VelocitySetCard {  // *INITIAL_VELOCITY
    int64_t nsid, nsidex;
    bool irigid;
    Vec3 v, w, ve, we;
    Where where;
  };
  struct GenerationCard {  // *INITIAL_VELOCITY_GENERATION
    int64_t id;
    int styp;
    double omega;
    Vec3 v, c, n;  // n: unit (or zero with OMEGA = 0)
    bool irigid;
    Where where;
  };
  struct DampingCard {
    int64_t lcid;
    double value;
    Where where;
  };
  struct ShapeCard {  // *DEMFEM_RIGID_SHAPE
    int64_t pid;
    fem::RigidShape shape;  // part unresolved
    Where where;
  };
  struct StlSurface {  // *DEMFEM_SURFACE_STL (stl_keyword.cpp)
    int64_t pid, mid;
    std::string file;  // FILE as the card gives it
    StlMesh mesh;      // scaled by SCALE
    Where where;
    // Resolved by the build: the part (index into fem::Model::parts) and
    // its shells' thickness.
    int32_t part = -1;
    double thickness = 0.0;
  };

  struct Build;  // resolving the records (fem_build.cpp)

  void warn(const Where& w, const std::string& msg) { warnings_.push_back(w.prefix() + msg); }

  void shell_card(const KeywordBlock& b, const Card& c);
  void thickness_card(const KeywordBlock& b, const Card& c);
  void section(const KeywordBlock& b, bool titled);
  void hourglass(const KeywordBlock& b, bool titled);
  // Card 1 of a material keyword (after its title card with _TITLE) that
  // takes at most `cards` cards: MID must be a positive id, RO is field 1.
  // Sets mc's kind, MID, RO and where; returns the card's fields.
  CardFields material_card(const KeywordBlock& b, bool titled, size_t cards, const Layout& layout,
                           fem::MaterialKind kind, MaterialCard& mc);
  void rigid(const KeywordBlock& b, bool titled);
  void viscoelastic(const KeywordBlock& b, bool titled);
  void rubber(const KeywordBlock& b, bool titled);
  void add_material(const MaterialCard& mc);
  void id_set(const KeywordBlock& b, bool titled, const std::string& kind, const std::vector<Field>& layout,
              std::map<int64_t, std::vector<int64_t>>& sets);
  void segment_set(const KeywordBlock& b, bool titled);
  void spc(const KeywordBlock& b, bool set);
  void point_load(const KeywordBlock& b, bool set);
  void pressure(const KeywordBlock& b, bool set);
  void motion(const KeywordBlock& b, Target target);
  void velocity(const KeywordBlock& b);
  void generation(const KeywordBlock& b);
  void damping(const KeywordBlock& b);
  void subcycle(const KeywordBlock& b);
  void bulk_viscosity(const KeywordBlock& b);
  // *SECTION_DISCRETE, the spring and damper materials, *ELEMENT_DISCRETE
  // (fem_discrete.cpp).
  void discrete_section(const KeywordBlock& b, bool titled);
  void discrete_material(const KeywordBlock& b, bool titled, fem::DiscreteMaterial::Kind kind);
  void discrete_elements(const KeywordBlock& b);
  // The discrete elements into `out` once its nodes are known: nodes[2 e],
  // nodes[2 e + 1] the FE node indices of card e's N1 and N2 (-1: not an FE
  // node).
  void resolve_discretes(const DeckView& in, fem::Model& out, const std::vector<int32_t>& nodes);
  void rigid_shape(const KeywordBlock& b);
  void surface_stl(const KeywordBlock& b);
  // The bytes of the STL file `path` (resolved): a restart's served copy,
  // else the disk's, kept among the deck's files.
  const std::string& stl_bytes(const std::string& path, const Where& w, const std::string& context);

  std::vector<SectionCard> sections_;
  std::vector<HourglassCard> hourglasses_;
  std::vector<MaterialCard> materials_;
  std::vector<ShellCard> shells_;
  std::vector<std::array<double, 4>> shell_thickness_;  // *ELEMENT_SHELL_THICKNESS cards
  bool thickness_pending_ = false;                      // the last shell awaits its thickness card
  std::map<int64_t, std::vector<int64_t>> part_sets_;
  std::map<int64_t, std::vector<int64_t>> shell_sets_;
  std::map<int64_t, SegmentSet> segment_sets_;
  std::vector<SpcCard> spcs_;
  std::vector<PointLoadCard> point_loads_;
  std::vector<PressureCard> pressures_;
  std::vector<MotionCard> motions_;
  std::vector<VelocitySetCard> velocities_;
  std::vector<GenerationCard> generations_;
  std::vector<DampingCard> dampings_;
  fem::Subcycle subcycle_;
  bool subcycle_given_ = false;
  fem::BulkViscosity bulk_viscosity_;
  bool bulk_viscosity_given_ = false;
  struct DiscreteSectionCard {
    int64_t id;
    Where where;
  };
  struct DiscreteMaterialCard {
    fem::DiscreteMaterial m;
    int64_t lcd = 0, lcr = 0;  // curve ids (S04)
    Where where;
  };
  struct DiscreteCard {
    int64_t eid, pid, n1, n2;
    double scale, offset;
    Where where;
  };
  std::vector<DiscreteSectionCard> discrete_sections_;
  std::vector<DiscreteMaterialCard> discrete_materials_;
  std::vector<DiscreteCard> discrete_cards_;
  std::vector<ShapeCard> shapes_;
  std::vector<StlSurface> stl_surfaces_;
  std::vector<std::string> warnings_;
  KeywordSink& sink_;
};

}  // namespace demfem::io
