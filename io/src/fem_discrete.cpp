// The discrete elements' keywords (fem/discrete.hpp): *SECTION_DISCRETE,
// *MAT_SPRING_ELASTIC (*MAT_S01), *MAT_DAMPER_VISCOUS (*MAT_S02),
// *MAT_SPRING_NONLINEAR_ELASTIC (*MAT_S04) and *ELEMENT_DISCRETE, read as
// they come; fem_build.cpp resolves their parts, nodes and curves. The
// values' rules are fem::DiscreteSet's; only what LS-DYNA has and demfem
// does not (rotational springs, orientations, deflection limits) is refused
// here.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "fem_keywords.hpp"

namespace demfem::io {
namespace {

const Layout kDiscreteSection = {{"SECID", 10}, {"DRO", 10}, {"KD", 10},  {"V0", 10},
                                 {"CL", 10},    {"FD", 10},  {"CDL", 10}, {"TDL", 10}};
const Layout kSpringElastic = {{"MID", 10}, {"K", 10}};
const Layout kDamperViscous = {{"MID", 10}, {"DC", 10}};
const Layout kSpringNonlinear = {{"MID", 10}, {"LCD", 10}, {"LCR", 10}};
// LS-DYNA's I8 columns, with S and OFFSET in 16.
const Layout kDiscrete = {{"EID", 8}, {"PID", 8}, {"N1", 8}, {"N2", 8},
                          {"VID", 8}, {"S", 16},  {"PF", 8}, {"OFFSET", 16}};

}  // namespace

int FemKeywords::discrete_section_line(int64_t secid) const {
  for (const DiscreteSectionCard& s : discrete_sections_)
    if (s.id == secid) return s.where.line;
  return 0;
}

Where FemKeywords::discrete_section_where(int64_t secid) const {
  for (const DiscreteSectionCard& s : discrete_sections_)
    if (s.id == secid) return s.where;
  return {};
}

void FemKeywords::discrete_section(const KeywordBlock& b, bool titled) {
  const size_t first = titled ? 1 : 0;
  need_cards(b, first + 1);
  for (size_t c = first; c < b.cards.size(); ++c) {
    const Where w = at(b, b.cards[c].line);
    const CardFields f(b.cards[c], kDiscreteSection, w);
    DiscreteSectionCard s{f.integer(0, 0), w};
    if (s.id <= 0) fail(w, "field SECID must be a positive section id");
    const std::string sec = "section " + str(s.id) + ": ";
    if (discrete_section_line(s.id) != 0 || shell_section_line(s.id) != 0)
      fail(w, "section " + str(s.id) + " is defined twice");
    if (f.integer(1, 0) != 0)
      fail(w, sec + "DRO " + str(f.integer(1, 0)) +
                  " is not supported: demfem's discrete elements are translational (DRO 0 or blank)");
    static const char* const limits[] = {"KD", "V0", "CL", "FD", "CDL", "TDL"};
    for (size_t k = 2; k < 8; ++k)
      if (f.real(k, 0.0) != 0.0)
        fail(w, sec + "field " + limits[k - 2] +
                    " is not supported (dynamic magnification, clearance, failure and deflection limits); "
                    "leave it blank");
    discrete_sections_.push_back(s);
  }
}

void FemKeywords::discrete_material(const KeywordBlock& b, bool titled, fem::DiscreteMaterial::Kind kind) {
  using Kind = fem::DiscreteMaterial::Kind;
  const size_t first = titled ? 1 : 0;
  need_cards(b, first + 1);
  if (b.cards.size() > first + 1) fail(at(b, b.cards[first + 1].line), "unexpected extra card");
  DiscreteMaterialCard mc;
  mc.where = at(b, b.cards[first].line);
  const Layout& layout = kind == Kind::SpringElastic   ? kSpringElastic
                         : kind == Kind::DamperViscous ? kDamperViscous
                                                       : kSpringNonlinear;
  const CardFields f(b.cards[first], layout, mc.where);
  fem::DiscreteMaterial& m = mc.m;
  m.kind = kind;
  m.id = f.integer(0, 0);
  if (m.id <= 0) fail(mc.where, "field MID must be a positive material id");
  const std::string mat = "material " + str(m.id) + ": ";
  for (const DiscreteMaterialCard& d : discrete_materials_)
    if (d.m.id == m.id) fail(mc.where, "material " + str(m.id) + " is defined twice");
  if (!material_keyword(m.id).empty())
    fail(mc.where, "material " + str(m.id) + " is defined twice (also a " + material_keyword(m.id) + ")");
  switch (kind) {
    case Kind::SpringElastic:
      m.k = f.real(1, 0.0);
      if (!(m.k >= 0.0)) fail(mc.where, mat + "field K must be >= 0");
      break;
    case Kind::DamperViscous:
      m.dc = f.real(1, 0.0);
      if (!(m.dc >= 0.0)) fail(mc.where, mat + "field DC must be >= 0");
      break;
    case Kind::SpringNonlinearElastic:
      mc.lcd = f.integer(1, 0);
      mc.lcr = f.integer(2, 0);
      if (mc.lcd <= 0) fail(mc.where, mat + "field LCD (the force against elongation curve) is required");
      if (mc.lcr < 0) fail(mc.where, mat + "field LCR must be a curve id or blank");
      break;
  }
  discrete_materials_.push_back(std::move(mc));
}

void FemKeywords::discrete_elements(const KeywordBlock& b) {
  need_cards(b, 1);
  for (const Card& c : b.cards) {
    const Where w = at(b, c.line);
    const CardFields f(c, kDiscrete, w);
    DiscreteCard d{f.integer(0, 0), f.integer(1, 0), f.integer(2, 0), f.integer(3, 0), 1.0, 0.0, w};
    if (d.eid <= 0) fail(w, "field EID must be a positive element id");
    const std::string el = "discrete element " + str(d.eid) + ": ";
    if (d.pid <= 0) fail(w, el + "field PID must be a positive part id");
    if (d.n1 <= 0 || d.n2 <= 0) fail(w, el + "fields N1 and N2 must be positive node ids");
    if (f.integer(4, 0) != 0)
      fail(w, el + "field VID (an orientation) is not supported: the element acts along N1-N2 (VID 0)");
    const double s = f.real(5, 0.0);
    d.scale = s == 0.0 ? 1.0 : s;  // blank: 1, as LS-DYNA reads it
    d.offset = f.real(7, 0.0);
    discrete_cards_.push_back(d);  // ids checked once all are read (fem_build.cpp)
  }
}

void FemKeywords::resolve_discretes(const DeckView& in, fem::Model& out, const std::vector<int32_t>& nodes) {
  {  // duplicate element ids: the later card is the error
    std::vector<std::pair<int64_t, size_t>> ids;
    for (size_t e = 0; e < discrete_cards_.size(); ++e) ids.push_back({discrete_cards_[e].eid, e});
    std::sort(ids.begin(), ids.end());
    for (size_t q = 1; q < ids.size(); ++q)
      if (ids[q].first == ids[q - 1].first)
        fail(discrete_cards_[ids[q].second].where,
             "discrete element " + str(ids[q].first) + " is defined twice");
  }
  for (const DiscreteMaterialCard& d : discrete_materials_)
    for (const Material& e : in.elastic)
      if (e.id == d.m.id)
        fail(d.where, "material " + str(d.m.id) + " is defined twice (also a *MAT_ELASTIC)");
  std::map<int64_t, int32_t> material_of;  // material id -> index into out.discrete_materials
  for (size_t e = 0; e < discrete_cards_.size(); ++e) {
    const DiscreteCard& c = discrete_cards_[e];
    const std::string el = "discrete element " + str(c.eid) + ": ";
    const PartCard* part = nullptr;
    for (const PartCard& p : in.discrete_parts)
      if (p.pid == c.pid) part = &p;
    if (!part) {
      for (const PartCard& p : in.shell_parts)
        if (p.pid == c.pid)
          fail(c.where, el + "part " + str(c.pid) +
                            " is a shell part; a discrete element's part needs a *SECTION_DISCRETE");
      for (const Part& p : in.sphere_parts)
        if (p.id == c.pid)
          fail(c.where, el + "part " + str(c.pid) +
                            " is a part of spheres; a discrete element's part needs a *SECTION_DISCRETE");
      fail(c.where, el + "part " + str(c.pid) + " is not defined (*PART)");
    }
    auto [it, fresh] = material_of.emplace(part->mid, static_cast<int32_t>(out.discrete_materials.size()));
    if (fresh) {
      const DiscreteMaterialCard* mc = nullptr;
      for (const DiscreteMaterialCard& d : discrete_materials_)
        if (d.m.id == part->mid) mc = &d;
      if (!mc) {
        std::string kind = material_keyword(part->mid);
        for (const Material& elastic : in.elastic)
          if (elastic.id == part->mid) kind = "*MAT_ELASTIC";
        fail(part->where,
             "material " + str(part->mid) + " of part " + str(c.pid) +
                 (kind.empty() ? " is not defined" : " is a " + kind) +
                 ": a part of discrete elements needs *MAT_SPRING_ELASTIC, *MAT_DAMPER_VISCOUS or "
                 "*MAT_SPRING_NONLINEAR_ELASTIC");
      }
      fem::DiscreteMaterial m = mc->m;
      if (mc->lcd != 0) m.curve = curve_index(in.curves, mc->lcd, mc->where);
      if (mc->lcr != 0) m.rate_curve = curve_index(in.curves, mc->lcr, mc->where);
      out.discrete_materials.push_back(m);
    }
    fem::DiscreteElement d;
    d.id = c.eid;
    d.part_id = c.pid;
    d.material = it->second;
    d.n1 = nodes[2 * e];
    d.n2 = nodes[2 * e + 1];
    for (const auto& [nid, index] : {std::pair{c.n1, d.n1}, std::pair{c.n2, d.n2}})
      if (index < 0)
        fail(c.where,
             el + "node " + str(nid) +
                 " is not a node of a shell or rigid part: demfem's discrete elements join FE nodes (a "
                 "sphere or a node no element uses has no place here)");
    d.scale = c.scale;
    d.offset = c.offset;
    out.discretes.push_back(d);
  }
}

}  // namespace demfem::io
