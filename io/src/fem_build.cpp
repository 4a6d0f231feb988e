// Resolving the FE records into a fem::Model once the whole deck is read:
// parts with their sections, materials and hourglass controls; the shell
// elements and the nodes they use; sets, constraints, loads and prescribed
// motions; the initial velocities of the FE nodes and of the spheres. The
// parts of *DEMFEM_SURFACE_STL join the parts and their nodes and shells
// the deck's, numbered above every id the deck uses.
#include <algorithm>
#include <map>

#include "demfem/base/status.hpp"
#include "fem_keywords.hpp"

namespace demfem::io {
namespace {

// The thickness of the shells of an STL part without a section, as a
// fraction of the mesh's largest extent (docs/keywords.md).
constexpr double kStlThickness = 0.01;

}  // namespace

struct FemKeywords::Build {
  FemKeywords& k;
  const DeckView& in;
  fem::Model& out;
  Particles& sp;
  std::map<int64_t, int32_t> part_of;            // part id -> index into out.parts
  std::vector<const SectionCard*> section_of;    // [parts]
  std::vector<int32_t> rigid_of;                 // [FE nodes] a rigid part index, or -1
  std::vector<std::vector<int32_t>> part_nodes;  // [parts] sorted node indices (filled on demand)
  // The nodes the deck's *ELEMENT_SHELLs use come first (sorted by id), those
  // of the STL surfaces after them: only the first are the deck's to name.
  size_t deck_nodes = 0;

  [[noreturn]] void fail(const Where& w, const std::string& msg) const { k.fail(w, msg); }

  const NodeCard* node(int64_t nid) const {
    const auto it = std::lower_bound(in.nodes.begin(), in.nodes.end(), nid,
                                     [](const NodeCard& a, int64_t id) { return a.nid < id; });
    return it != in.nodes.end() && it->nid == nid ? &*it : nullptr;
  }
  int64_t sphere(int64_t nid) const {
    const auto it = std::lower_bound(in.spheres.begin(), in.spheres.end(), std::make_pair(nid, uint32_t{0}));
    return it != in.spheres.end() && it->first == nid ? static_cast<int64_t>(it->second) : -1;
  }
  int32_t fe(int64_t nid) const {
    const auto end = out.node_id.begin() + static_cast<std::ptrdiff_t>(deck_nodes);
    const auto it = std::lower_bound(out.node_id.begin(), end, nid);
    return it != end && *it == nid ? static_cast<int32_t>(it - out.node_id.begin()) : -1;
  }
  int sphere_part(int64_t pid) const {
    for (size_t p = 0; p < in.sphere_parts.size(); ++p)
      if (in.sphere_parts[p].id == pid) return static_cast<int>(p);
    return -1;
  }

  int curve(int64_t lcid, const Where& w) const { return lcid == 0 ? -1 : k.curve_index(in.curves, lcid, w); }

  // A node the FE keywords name: it must be a node of a shell element.
  int32_t shell_node(int64_t nid, const Where& w, const std::string& context) const {
    const int32_t i = fe(nid);
    if (i >= 0) return i;
    const std::string n = context + "node " + str(nid);
    if (!node(nid)) fail(w, n + " is not defined (*NODE)");
    if (sphere(nid) >= 0) fail(w, n + " is a discrete sphere, not a shell node");
    fail(w, n + " is not a shell node (no *ELEMENT_SHELL uses it)");
  }
  const std::vector<int64_t>& node_set(int64_t sid, const Where& w) const {
    const auto it = in.node_sets.find(sid);
    if (it == in.node_sets.end()) fail(w, "node set " + str(sid) + " is not defined (*SET_NODE_LIST)");
    return it->second;
  }
  std::vector<int32_t> shell_nodes(bool set, int64_t id, const Where& w) const {
    if (!set) return {shell_node(id, w, "")};
    std::vector<int32_t> nodes;
    for (int64_t nid : node_set(id, w)) nodes.push_back(shell_node(nid, w, "node set " + str(id) + ": "));
    return nodes;
  }
  void not_rigid(int32_t node, const Where& w, const std::string& instead) const {
    if (rigid_of[static_cast<size_t>(node)] >= 0)
      fail(w, "node " + str(out.node_id[static_cast<size_t>(node)]) + " belongs to rigid part " +
                  str(out.parts[static_cast<size_t>(rigid_of[static_cast<size_t>(node)])].id) + ": " +
                  instead);
  }

  void materials_and_parts();
  void stl_parts(std::map<int64_t, int32_t>& used);
  void elements();
  void constraints_and_loads();
  void velocities();
  const std::vector<int32_t>& nodes_of_part(int32_t part);
};

void FemKeywords::Build::materials_and_parts() {
  for (const MaterialCard& mc : k.materials_)
    for (const Material& e : in.elastic)
      if (e.id == mc.m.id)
        fail(mc.where, "material " + str(e.id) + " is defined twice (also a *MAT_ELASTIC)");
  std::map<int64_t, int32_t> used;  // material id -> index into out.materials
  for (const PartCard& pc : in.shell_parts) {
    const std::string part = "part " + str(pc.pid);
    fem::Part p;
    p.id = pc.pid;
    p.title = pc.title;
    const SectionCard* section = nullptr;
    for (const SectionCard& s : k.sections_)
      if (s.id == pc.secid) section = &s;
    p.formulation = section->formulation;
    p.section = section->params;
    if (pc.hgid != 0) {
      const HourglassCard* hg = nullptr;
      for (const HourglassCard& h : k.hourglasses_)
        if (h.id == pc.hgid) hg = &h;
      if (!hg) fail(pc.where, "hourglass " + str(pc.hgid) + " of " + part + " is not defined (*HOURGLASS)");
      p.hourglass = hg->hg;
    }
    auto [it, fresh] = used.emplace(pc.mid, static_cast<int32_t>(out.materials.size()));
    if (fresh) {
      const fem::Material* m = nullptr;
      fem::Material elastic;
      for (const Material& e : in.elastic)
        if (e.id == pc.mid) {
          elastic.id = e.id;
          elastic.kind = fem::MaterialKind::Elastic;
          elastic.density = e.density;
          elastic.youngs = e.youngs;
          elastic.poisson = e.poisson;
          m = &elastic;
        }
      for (const MaterialCard& mc : k.materials_)
        if (mc.m.id == pc.mid) m = &mc.m;
      if (!m)
        fail(
            pc.where,
            "material " + str(pc.mid) + " of " + part +
                " is not defined (*MAT_ELASTIC, *MAT_RIGID, *MAT_VISCOELASTIC or *MAT_MOONEY-RIVLIN_RUBBER)");
      out.materials.push_back(*m);
    }
    p.material = it->second;
    if (pc.inertia) {
      if (out.materials[static_cast<size_t>(p.material)].kind != fem::MaterialKind::Rigid)
        fail(pc.where, part + " is not rigid: *PART_INERTIA needs a *MAT_RIGID material (material " +
                           str(pc.mid) + " is not)");
      if (!(pc.tm > 0.0)) fail(pc.where, part + ": field TM (mass) must be positive");
      for (int a = 0; a < 3; ++a)
        if (!(pc.tensor[a][a] > 0.0))
          fail(pc.where, part + ": fields IXX, IYY, IZZ (principal moments) must be positive");
      p.given_inertia = true;
      p.mass = pc.tm;
      p.centre = pc.centre;
      p.inertia = pc.tensor;
    }
    part_of[p.id] = static_cast<int32_t>(out.parts.size());
    section_of.push_back(section);
    out.parts.push_back(std::move(p));
  }
  stl_parts(used);
}

// *DEMFEM_SURFACE_STL: a PID that a *PART defines (its SECID a
// *SECTION_SHELL) takes the triangles as its elements, with its section's
// thickness (the mean of T1..T4) and its material (MID blank or the same);
// any other PID is a new part of material MID, its shells 1 % of the
// mesh's largest extent thick. Either way a *MAT_RIGID part.
void FemKeywords::Build::stl_parts(std::map<int64_t, int32_t>& used) {
  for (StlSurface& s : k.stl_surfaces_) {
    const std::string part = "part " + str(s.pid);
    if (const auto it = part_of.find(s.pid); it != part_of.end()) {
      const fem::Part& p = out.parts[static_cast<size_t>(it->second)];
      const PartCard* pc = nullptr;
      for (const PartCard& c : in.shell_parts)
        if (c.pid == s.pid) pc = &c;
      const std::string card = " (*PART at " + pc->where.file + ":" + std::to_string(pc->where.line) + ")";
      if (s.mid != 0 && s.mid != pc->mid)
        fail(s.where, part + card + " has material " + str(pc->mid) + ", not MID " + str(s.mid) +
                          ": leave MID blank for a part its *PART defines");
      if (out.materials[static_cast<size_t>(p.material)].kind != fem::MaterialKind::Rigid)
        fail(s.where, part + card + " is not a *MAT_RIGID part: the part of an STL file is a rigid body");
      const std::array<double, 4>& t = section_of[static_cast<size_t>(it->second)]->t;
      s.thickness = 0.25 * (t[0] + t[1] + t[2] + t[3]);
      s.part = it->second;
      continue;
    }
    if (sphere_part(s.pid) >= 0)
      fail(s.where, part +
                        " is a *PART of spheres (its SECID is 0 or a *SECTION_SOLID): give the STL part an "
                        "id of its own, or a *PART with a *SECTION_SHELL");
    if (s.mid == 0)
      fail(s.where, part +
                        ": field MID is required (the *MAT_RIGID of the part), unless a *PART with a "
                        "*SECTION_SHELL defines the part");
    const fem::Material* m = nullptr;
    for (const MaterialCard& mc : k.materials_)
      if (mc.m.id == s.mid) m = &mc.m;
    for (const Material& e : in.elastic)
      if (e.id == s.mid)
        fail(s.where,
             part + ": material " + str(s.mid) + " is a *MAT_ELASTIC; an STL part needs a *MAT_RIGID");
    if (!m) fail(s.where, part + ": material " + str(s.mid) + " is not defined (*MAT_RIGID)");
    if (m->kind != fem::MaterialKind::Rigid)
      fail(s.where, part + ": material " + str(s.mid) + " is a " + k.material_keyword(s.mid) +
                        "; an STL part needs a *MAT_RIGID");
    const auto [mat, fresh] = used.emplace(s.mid, static_cast<int32_t>(out.materials.size()));
    if (fresh) out.materials.push_back(*m);
    fem::Part p;
    p.id = s.pid;
    p.title = s.file;
    p.material = mat->second;
    // No section: the thickness gives the rigid body its mass and the
    // coupling its contact face (SFT t / 2 off the triangles); 1 % of the
    // mesh's size keeps both independent of the units.
    Vec3 lo = s.mesh.vertices.front(), hi = lo;
    for (const Vec3& x : s.mesh.vertices)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], x[a]);
        hi[a] = std::max(hi[a], x[a]);
      }
    s.thickness = kStlThickness * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    s.part = static_cast<int32_t>(out.parts.size());
    part_of[p.id] = s.part;
    section_of.push_back(nullptr);  // deck shells cannot join it (elements())
    out.parts.push_back(std::move(p));
  }
}

void FemKeywords::Build::elements() {
  std::vector<ShellCard>& shells = k.shells_;
  auto where = [&](const ShellCard& s) {
    return Where{*s.file, s.thickness_keyword ? "ELEMENT_SHELL_THICKNESS" : "ELEMENT_SHELL", s.line};
  };
  std::vector<int32_t> part(shells.size());
  for (size_t e = 0; e < shells.size(); ++e) {
    const ShellCard& s = shells[e];
    const auto it = part_of.find(s.pid);
    if (it == part_of.end()) {
      const std::string element = "element " + str(s.eid) + ": ";
      if (sphere_part(s.pid) >= 0)
        fail(where(s),
             element + "part " + str(s.pid) + " is not a shell part (its SECID is not a *SECTION_SHELL)");
      fail(where(s), element + "part " + str(s.pid) + " is not defined (*PART)");
    }
    if (!section_of[static_cast<size_t>(it->second)])
      for (const StlSurface& stl : k.stl_surfaces_)
        if (stl.pid == s.pid)
          fail(where(s),
               "element " + str(s.eid) + ": part " + str(s.pid) + " is the part of a *DEMFEM_SURFACE_STL (" +
                   stl.where.file + ":" + std::to_string(stl.where.line) +
                   ") without a *PART: give it a *PART with a *SECTION_SHELL to add elements to it");
    part[e] = it->second;
  }
  {  // duplicate element ids: the later card is the error
    std::vector<std::pair<int64_t, uint32_t>> ids(shells.size());
    for (size_t e = 0; e < shells.size(); ++e) ids[e] = {shells[e].eid, static_cast<uint32_t>(e)};
    std::sort(ids.begin(), ids.end());
    for (size_t q = 1; q < ids.size(); ++q)
      if (ids[q].first == ids[q - 1].first)
        fail(where(shells[ids[q].second]), "element " + str(ids[q].first) +
                                               " is defined twice (first at line " +
                                               std::to_string(shells[ids[q - 1].second].line) + ")");
  }
  // The FE nodes: those the shells use, sorted by id.
  std::vector<int64_t>& ids = out.node_id;
  ids.reserve(4 * shells.size());
  for (const ShellCard& s : shells) ids.insert(ids.end(), s.n.begin(), s.n.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  ids.shrink_to_fit();
  // The first element (in card order) that uses node `nid`: where an error about it is.
  auto first_user = [&](int64_t nid) -> const ShellCard& {
    for (const ShellCard& s : shells)
      if (std::find(s.n.begin(), s.n.end(), nid) != s.n.end()) return s;
    return shells.front();
  };
  // Positions by a merge of the sorted ids with the sorted *NODE cards;
  // none may be a sphere (a merge with the sorted sphere ids).
  out.x0.resize(ids.size());
  out.v0.assign(ids.size(), Vec3{});
  out.w0.assign(ids.size(), Vec3{});
  for (size_t i = 0, q = 0, r = 0; i < ids.size(); ++i) {
    while (q < in.nodes.size() && in.nodes[q].nid < ids[i]) ++q;
    if (q == in.nodes.size() || in.nodes[q].nid != ids[i]) {
      const ShellCard& s = first_user(ids[i]);
      fail(where(s), "element " + str(s.eid) + ": node " + str(ids[i]) + " is not defined (*NODE)");
    }
    out.x0[i] = in.nodes[q].x;
    while (r < in.spheres.size() && in.spheres[r].first < ids[i]) ++r;
    if (r < in.spheres.size() && in.spheres[r].first == ids[i]) {
      const ShellCard& s = first_user(ids[i]);
      fail(where(s), "element " + str(s.eid) + ": node " + str(ids[i]) +
                         " is a discrete sphere; a node cannot be both a sphere and a shell node");
    }
  }
  // Node id -> index: a table when the ids are dense (the usual case), else a search.
  std::vector<int32_t> table;
  const int64_t lo = ids.empty() ? 0 : ids.front();
  if (!ids.empty() && ids.back() - lo < 4 * static_cast<int64_t>(ids.size()) + 1024) {
    table.assign(static_cast<size_t>(ids.back() - lo + 1), -1);
    for (size_t i = 0; i < ids.size(); ++i) table[static_cast<size_t>(ids[i] - lo)] = static_cast<int32_t>(i);
  }
  deck_nodes = ids.size();
  auto index = [&](int64_t nid) { return table.empty() ? fe(nid) : table[static_cast<size_t>(nid - lo)]; };
  // The STL surfaces' nodes, numbered above every node id of the deck
  // (*NODE, generated spheres, node sets), surface after surface, each's by
  // first use: the ids stay sorted.
  int64_t node_id = ids.empty() ? 0 : ids.back();
  if (!in.nodes.empty()) node_id = std::max(node_id, in.nodes.back().nid);
  if (!in.spheres.empty()) node_id = std::max(node_id, in.spheres.back().first);
  for (const auto& [sid, members] : in.node_sets)
    if (!members.empty()) node_id = std::max(node_id, members.back());
  std::vector<int32_t> stl_first;  // [STL surfaces] the index of its first node
  for (const StlSurface& s : k.stl_surfaces_) {
    stl_first.push_back(static_cast<int32_t>(ids.size()));
    for (const Vec3& x : s.mesh.vertices) {
      ids.push_back(++node_id);
      out.x0.push_back(x);
    }
  }
  out.v0.resize(ids.size());
  out.w0.resize(ids.size());
  // Their shells' ids above every element id (the shells', the shell sets').
  int64_t element_id = 0;
  for (const ShellCard& s : shells) element_id = std::max(element_id, s.eid);
  for (const auto& [sid, members] : k.shell_sets_)
    if (!members.empty()) element_id = std::max(element_id, members.back());
  // One block per part that has elements, in part order; elements in card order.
  std::vector<size_t> count(out.parts.size(), 0);
  for (int32_t p : part) ++count[static_cast<size_t>(p)];
  for (const StlSurface& s : k.stl_surfaces_) count[static_cast<size_t>(s.part)] += s.mesh.triangles.size();
  std::vector<int32_t> block_of(out.parts.size(), -1);
  for (size_t p = 0; p < out.parts.size(); ++p)
    if (count[p] > 0) {
      block_of[p] = static_cast<int32_t>(out.blocks.size());
      fem::ElementBlock b;
      b.part = static_cast<int32_t>(p);
      b.id.reserve(count[p]);
      b.node.reserve(count[p]);
      b.thickness.reserve(count[p]);
      out.blocks.push_back(std::move(b));
    }
  rigid_of.assign(ids.size(), -1);
  for (size_t e = 0; e < shells.size(); ++e) {
    const ShellCard& s = shells[e];
    const size_t p = static_cast<size_t>(part[e]);
    fem::ElementBlock& b = out.blocks[static_cast<size_t>(block_of[p])];
    std::array<int32_t, 4> n{};
    for (size_t a = 0; a < 4; ++a) n[a] = index(s.n[a]);
    const std::array<double, 4>& ts = section_of[p]->t;
    double t = 0.0;
    for (size_t a = 0; a < 4; ++a) {
      const double given = s.thickness >= 0 ? k.shell_thickness_[static_cast<size_t>(s.thickness)][a] : 0.0;
      t += given > 0.0 ? given : ts[a];
    }
    b.id.push_back(s.eid);
    b.node.push_back(n);
    b.thickness.push_back(0.25 * t);
    if (out.materials[static_cast<size_t>(out.parts[p].material)].kind == fem::MaterialKind::Rigid)
      for (int32_t a : n) rigid_of[static_cast<size_t>(a)] = static_cast<int32_t>(p);
  }
  for (size_t q = 0; q < k.stl_surfaces_.size(); ++q) {
    StlSurface& s = k.stl_surfaces_[q];
    fem::ElementBlock& b = out.blocks[static_cast<size_t>(block_of[static_cast<size_t>(s.part)])];
    const int32_t first = stl_first[q];
    for (const std::array<int32_t, 3>& t : s.mesh.triangles) {
      b.id.push_back(++element_id);
      b.node.push_back({first + t[0], first + t[1], first + t[2], first + t[2]});
      b.thickness.push_back(s.thickness);
    }
    for (size_t v = 0; v < s.mesh.vertices.size(); ++v)
      rigid_of[static_cast<size_t>(first) + v] = s.part;  // a *MAT_RIGID part (stl_parts)
    s.mesh = {};
  }
  std::vector<ShellCard>().swap(shells);
  std::vector<std::array<double, 4>>().swap(k.shell_thickness_);
  part_nodes.resize(out.parts.size());
}

const std::vector<int32_t>& FemKeywords::Build::nodes_of_part(int32_t part) {
  std::vector<int32_t>& nodes = part_nodes[static_cast<size_t>(part)];
  if (!nodes.empty()) return nodes;
  for (const fem::ElementBlock& b : out.blocks)
    if (b.part == part)
      for (const std::array<int32_t, 4>& n : b.node) nodes.insert(nodes.end(), n.begin(), n.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

void FemKeywords::Build::constraints_and_loads() {
  std::map<int32_t, unsigned> fixed;
  for (const SpcCard& s : k.spcs_)
    for (int32_t i : shell_nodes(s.set, s.id, s.where)) {
      not_rigid(i, s.where, "constrain a rigid part through CMO, CON1, CON2 of its *MAT_RIGID");
      fixed[i] |= s.fixed;
    }
  for (const auto& [node, bits] : fixed) out.constraints.push_back({node, bits});
  for (const PointLoadCard& l : k.point_loads_) {
    const int c = curve(l.lcid, l.where);
    for (int32_t i : shell_nodes(l.set, l.id, l.where)) out.point_loads.push_back({i, l.dof, c, l.sf});
  }
  for (const PressureCard& p : k.pressures_) {
    const int c = curve(p.lcid, p.where);
    auto add = [&](const std::array<int64_t, 4>& n, const std::string& context) {
      fem::SegmentPressure s;
      for (size_t a = 0; a < 4; ++a) s.node[a] = shell_node(n[a], p.where, context);
      s.curve = c;
      s.scale = p.sf;
      s.arrival = p.at;
      out.pressures.push_back(s);
    };
    if (p.ssid == 0) {
      add(p.n, "segment: ");
      continue;
    }
    const auto set = k.segment_sets_.find(p.ssid);
    if (set == k.segment_sets_.end())
      fail(p.where, "segment set " + str(p.ssid) + " is not defined (*SET_SEGMENT)");
    for (const std::array<int64_t, 4>& n : set->second.segments) add(n, "segment set " + str(p.ssid) + ": ");
  }
  for (const MotionCard& m : k.motions_) {
    fem::PrescribedMotion pm;
    pm.dof = m.dof;
    pm.vad = m.vad;
    pm.curve = curve(m.lcid, m.where);
    pm.scale = m.sf;
    pm.birth = m.birth;
    pm.death = m.death;
    if (m.target == Target::Rigid) {
      const auto it = part_of.find(m.id);
      const std::string part = "part " + str(m.id);
      if (it == part_of.end()) {
        if (sphere_part(m.id) >= 0) fail(m.where, part + " is a sphere part, not a *MAT_RIGID shell part");
        fail(m.where, part + " is not defined (*PART)");
      }
      const fem::Part& p = out.parts[static_cast<size_t>(it->second)];
      if (out.materials[static_cast<size_t>(p.material)].kind != fem::MaterialKind::Rigid)
        fail(m.where, part + " is not a *MAT_RIGID part");
      pm.rigid_part = it->second;
      out.motions.push_back(pm);
      continue;
    }
    for (int32_t i : shell_nodes(m.target == Target::NodeSet, m.id, m.where)) {
      not_rigid(i, m.where, "use *BOUNDARY_PRESCRIBED_MOTION_RIGID for the part");
      pm.node = i;
      out.motions.push_back(pm);
    }
  }
  if (!k.dampings_.empty()) {
    const DampingCard& d = k.dampings_.front();
    out.damping.curve = curve(d.lcid, d.where);
    out.damping.value = d.value;
  }
  out.subcycle = k.subcycle_;
  out.bulk_viscosity = k.bulk_viscosity_;
}

// In this order, later ones winning: *INITIAL_VELOCITY, *INITIAL_VELOCITY_NODE,
// *INITIAL_VELOCITY_GENERATION, then *PART_INERTIA on the nodes of its rigid
// part unless a card with IRIGID != 0 set them.
void FemKeywords::Build::velocities() {
  std::vector<uint8_t> overwritten(out.nodes(), 0);  // by a card with IRIGID != 0
  struct Targets {
    std::vector<int32_t> fe;
    std::vector<uint32_t> spheres;
  };
  auto everything = [&] {
    Targets t;
    t.fe.resize(out.nodes());
    for (size_t i = 0; i < t.fe.size(); ++i) t.fe[i] = static_cast<int32_t>(i);
    t.spheres.resize(sp.size());
    for (size_t i = 0; i < t.spheres.size(); ++i) t.spheres[i] = static_cast<uint32_t>(i);
    return t;
  };
  auto add_node = [&](Targets& t, int64_t nid, const Where& w, const std::string& context) {
    if (const int32_t i = fe(nid); i >= 0) return t.fe.push_back(i);
    if (const int64_t s = sphere(nid); s >= 0) return t.spheres.push_back(static_cast<uint32_t>(s));
    if (!node(nid)) fail(w, context + "node " + str(nid) + " is not defined (*NODE)");
    fail(w, context + "node " + str(nid) + " is neither a discrete sphere nor a shell node");
  };
  auto node_set_targets = [&](int64_t sid, const Where& w) {
    Targets t;
    for (int64_t nid : node_set(sid, w)) add_node(t, nid, w, "node set " + str(sid) + ": ");
    return t;
  };
  auto add_part = [&](Targets& t, int64_t pid, const Where& w) {
    if (const auto it = part_of.find(pid); it != part_of.end()) {
      const std::vector<int32_t>& nodes = nodes_of_part(it->second);
      t.fe.insert(t.fe.end(), nodes.begin(), nodes.end());
      return;
    }
    const int p = sphere_part(pid);
    if (p < 0) fail(w, "part " + str(pid) + " is not defined (*PART)");
    for (size_t s = 0; s < sp.size(); ++s)
      if (sp.part[s] == p) t.spheres.push_back(static_cast<uint32_t>(s));
  };
  auto apply = [&](const Targets& t, const Vec3& v, const Vec3& w, bool irigid) {
    for (int32_t i : t.fe) {
      out.v0[static_cast<size_t>(i)] = v;
      out.w0[static_cast<size_t>(i)] = w;
      if (irigid) overwritten[static_cast<size_t>(i)] = 1;
    }
    for (uint32_t s : t.spheres) {
      sp.v[s] = v;
      sp.w[s] = w;
    }
  };
  for (const VelocitySetCard& c : k.velocities_) {
    apply(c.nsid == 0 ? everything() : node_set_targets(c.nsid, c.where), c.v, c.w, c.irigid);
    if (c.nsidex > 0) apply(node_set_targets(c.nsidex, c.where), c.ve, c.we, c.irigid);
  }
  for (const VelocityCard& c : in.node_velocities) {
    Targets t;
    add_node(t, c.nid, Where{*c.file, "INITIAL_VELOCITY_NODE", c.line}, "");
    apply(t, c.v, c.w, false);
  }
  for (const GenerationCard& g : k.generations_) {
    Targets t;
    if (g.id == 0) {
      t = everything();
    } else if (g.styp == 3) {
      t = node_set_targets(g.id, g.where);
    } else if (g.styp == 2) {
      add_part(t, g.id, g.where);
    } else {
      const auto set = k.part_sets_.find(g.id);
      if (set == k.part_sets_.end())
        fail(g.where, "part set " + str(g.id) + " is not defined (*SET_PART_LIST)");
      for (int64_t pid : set->second) add_part(t, pid, g.where);
    }
    const Vec3 omega = g.omega * g.n;
    for (int32_t i : t.fe) {
      const size_t n = static_cast<size_t>(i);
      out.v0[n] = rigid_motion_velocity(g.v, omega, g.c, out.x0[n]);
      out.w0[n] = omega;
      if (g.irigid) overwritten[n] = 1;
    }
    for (uint32_t s : t.spheres) {
      sp.v[s] = rigid_motion_velocity(g.v, omega, g.c, sp.x[s]);
      sp.w[s] = omega;
    }
  }
  for (const PartCard& pc : in.shell_parts) {
    if (!pc.inertia) continue;
    for (int32_t i : nodes_of_part(part_of.at(pc.pid))) {
      const size_t n = static_cast<size_t>(i);
      if (overwritten[n]) continue;
      out.v0[n] = rigid_motion_velocity(pc.vt, pc.vr, pc.centre, out.x0[n]);
      out.w0[n] = pc.vr;
    }
  }
}

void FemKeywords::build(const DeckView& in, fem::Model& out, Particles& spheres,
                        std::vector<std::string>& warnings) {
  Build b{*this, in, out, spheres, {}, {}, {}, {}, 0};
  b.materials_and_parts();
  b.elements();
  b.constraints_and_loads();
  b.velocities();
  std::vector<int32_t> discrete_nodes;
  for (const DiscreteCard& c : discrete_cards_) {
    discrete_nodes.push_back(b.fe(c.n1));
    discrete_nodes.push_back(b.fe(c.n2));
  }
  resolve_discretes(in, out, discrete_nodes);
  for (const ShapeCard& sc : shapes_) {
    fem::RigidShape sh = sc.shape;
    sh.part = out.part_index(sc.pid);
    if (sh.part < 0)
      fail(sc.where, "part " + str(sc.pid) + " is not an FE shell part (*PART with a *SECTION_SHELL)");
    if (out.materials[static_cast<size_t>(out.parts[static_cast<size_t>(sh.part)].material)].kind !=
        fem::MaterialKind::Rigid)
      fail(sc.where, "part " + str(sc.pid) + " is not a *MAT_RIGID part: a shape moves with a rigid body");
    out.shapes.push_back(sh);
  }
  warnings.insert(warnings.end(), warnings_.begin(), warnings_.end());
}

}  // namespace demfem::io
