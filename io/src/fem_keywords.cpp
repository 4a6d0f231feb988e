// Reading the cards of the FE keywords into records; the checks that need
// nothing beyond the card itself are made here, with the card's line.
#include "fem_keywords.hpp"

#include <algorithm>
#include <cmath>

#include "demfem/base/status.hpp"

namespace demfem::io {
namespace {

const Layout kTitle = {{"TITLE", 80}};
const Layout kSection1 = {{"SECID", 10}, {"ELFORM", 10},  {"SHRF", 10},  {"NIP", 10},
                          {"PROPT", 10}, {"QR/IRID", 10}, {"ICOMP", 10}, {"SETYP", 10}};
const Layout kSection2 = {{"T1", 10},   {"T2", 10},    {"T3", 10},   {"T4", 10},
                          {"NLOC", 10}, {"MAREA", 10}, {"IDOF", 10}, {"EDGSET", 10}};
const Layout kHourglass = {{"HGID", 10}, {"IHQ", 10}, {"QM", 10}, {"IBQ", 10},
                           {"Q1", 10},   {"Q2", 10},  {"QB", 10}, {"QW", 10}};
const Layout kShell = {{"EID", 8}, {"PID", 8}, {"N1", 8}, {"N2", 8}, {"N3", 8},
                       {"N4", 8},  {"N5", 8},  {"N6", 8}, {"N7", 8}, {"N8", 8}};
const Layout kShellThickness = {{"THIC1", 16}, {"THIC2", 16}, {"THIC3", 16}, {"THIC4", 16}, {"BETA", 16}};
const Layout kRigid1 = {{"MID", 10}, {"RO", 10},     {"E", 10}, {"PR", 10},
                        {"N", 10},   {"COUPLE", 10}, {"M", 10}, {"ALIAS", 10}};
const Layout kRigid2 = {{"CMO", 10}, {"CON1", 10}, {"CON2", 10}};
const Layout kVisco = {{"MID", 10}, {"RO", 10},   {"BULK", 10}, {"G0", 10},
                       {"GI", 10},  {"BETA", 10}, {"REF", 10}};
const Layout kRubber1 = {{"MID", 10}, {"RO", 10}, {"PR", 10}, {"A", 10}, {"B", 10}, {"REF", 10}};
const Layout kRubber2 = {{"SGL", 10}, {"SW", 10}, {"ST", 10}, {"LCID", 10}};
const Layout kSetHeader = {{"SID", 10}, {"DA1", 10}, {"DA2", 10}, {"DA3", 10}, {"DA4", 10}, {"SOLVER", 10}};
const Layout kPartList = {{"PID1", 10}, {"PID2", 10}, {"PID3", 10}, {"PID4", 10},
                          {"PID5", 10}, {"PID6", 10}, {"PID7", 10}, {"PID8", 10}};
const Layout kShellList = {{"EID1", 10}, {"EID2", 10}, {"EID3", 10}, {"EID4", 10},
                           {"EID5", 10}, {"EID6", 10}, {"EID7", 10}, {"EID8", 10}};
const Layout kSegment = {{"N1", 10}, {"N2", 10}, {"N3", 10}, {"N4", 10},
                         {"A1", 10}, {"A2", 10}, {"A3", 10}, {"A4", 10}};
const Layout kSpcNode = {{"NID", 10},  {"CID", 10},   {"DOFX", 10},  {"DOFY", 10},
                         {"DOFZ", 10}, {"DOFRX", 10}, {"DOFRY", 10}, {"DOFRZ", 10}};
const Layout kSpcSet = {{"NSID", 10}, {"CID", 10},   {"DOFX", 10},  {"DOFY", 10},
                        {"DOFZ", 10}, {"DOFRX", 10}, {"DOFRY", 10}, {"DOFRZ", 10}};
const Layout kLoadNode = {{"NID", 10}, {"DOF", 10}, {"LCID", 10}, {"SF", 10},
                          {"CID", 10}, {"M1", 10},  {"M2", 10},   {"M3", 10}};
const Layout kLoadSet = {{"NSID", 10}, {"DOF", 10}, {"LCID", 10}, {"SF", 10},
                         {"CID", 10},  {"M1", 10},  {"M2", 10},   {"M3", 10}};
const Layout kLoadSegment = {{"LCID", 10}, {"SF", 10}, {"AT", 10}, {"N1", 10},
                             {"N2", 10},   {"N3", 10}, {"N4", 10}, {"N5", 10}};
const Layout kLoadSegmentSet = {{"SSID", 10}, {"LCID", 10}, {"SF", 10}, {"AT", 10}, {"DT", 10}};
const Layout kMotion = {{"TYPEID", 10}, {"DOF", 10}, {"VAD", 10},   {"LCID", 10},
                        {"SF", 10},     {"VID", 10}, {"DEATH", 10}, {"BIRTH", 10}};
const Layout kVelocity1 = {{"NSID", 10}, {"NSIDEX", 10}, {"BOXID", 10}, {"IRIGID", 10}, {"ICID", 10}};
const Layout kVelocity2 = {{"VX", 10}, {"VY", 10}, {"VZ", 10}, {"VXR", 10}, {"VYR", 10}, {"VZR", 10}};
const Layout kVelocity3 = {{"VXE", 10}, {"VYE", 10}, {"VZE", 10}, {"VXRE", 10}, {"VYRE", 10}, {"VZRE", 10}};
const Layout kGeneration1 = {{"ID", 10}, {"STYP", 10}, {"OMEGA", 10}, {"VX", 10},
                             {"VY", 10}, {"VZ", 10},   {"IVATN", 10}, {"ICID", 10}};
const Layout kGeneration2 = {{"XC", 10}, {"YC", 10}, {"ZC", 10},    {"NX", 10},
                             {"NY", 10}, {"NZ", 10}, {"PHASE", 10}, {"IRIGID", 10}};
const Layout kDamping = {{"LCID", 10}, {"VALDMP", 10}, {"STX", 10}, {"STY", 10},
                         {"STZ", 10},  {"SRX", 10},    {"SRY", 10}, {"SRZ", 10}};

const Layout kSubcycle = {{"K", 10}, {"L", 10}};
const Layout kBulkViscosity = {{"Q1", 10}, {"Q2", 10}, {"TYPE", 10}, {"BTYPE", 10}, {"TSTYPE", 10}};

bool valid_dof(int64_t dof) { return (dof >= 1 && dof <= 3) || (dof >= 5 && dof <= 7); }

}  // namespace

void FemKeywords::card(const KeywordBlock& b, const Card& c) {
  const bool with_thickness = b.name == "ELEMENT_SHELL_THICKNESS";
  if (with_thickness && thickness_pending_) return thickness_card(b, c);
  if (c.text.empty()) return;  // a blank card adds no element
  shell_card(b, c);
  thickness_pending_ = with_thickness;
}

void FemKeywords::end_streamed(const KeywordBlock&) {
  // A last element without its thickness card (a trailing blank line is
  // spacing) takes the section's.
  thickness_pending_ = false;
}

bool FemKeywords::read(const KeywordBlock& b) {
  using F = FemKeywords;
  using Spring = fem::DiscreteMaterial::Kind;
  static const std::vector<KeywordEntry<F>> table = {
      {"SECTION_SHELL", [](F& k, const KeywordBlock& kb) { k.section(kb, false); }},
      {"SECTION_SHELL_TITLE", [](F& k, const KeywordBlock& kb) { k.section(kb, true); }},
      {"HOURGLASS", [](F& k, const KeywordBlock& kb) { k.hourglass(kb, false); }},
      {"HOURGLASS_TITLE", [](F& k, const KeywordBlock& kb) { k.hourglass(kb, true); }},
      {"MAT_RIGID", [](F& k, const KeywordBlock& kb) { k.rigid(kb, false); }},
      {"MAT_RIGID_TITLE", [](F& k, const KeywordBlock& kb) { k.rigid(kb, true); }},
      {"MAT_020", [](F& k, const KeywordBlock& kb) { k.rigid(kb, false); }},
      {"MAT_020_TITLE", [](F& k, const KeywordBlock& kb) { k.rigid(kb, true); }},
      {"MAT_VISCOELASTIC", [](F& k, const KeywordBlock& kb) { k.viscoelastic(kb, false); }},
      {"MAT_VISCOELASTIC_TITLE", [](F& k, const KeywordBlock& kb) { k.viscoelastic(kb, true); }},
      {"MAT_006", [](F& k, const KeywordBlock& kb) { k.viscoelastic(kb, false); }},
      {"MAT_006_TITLE", [](F& k, const KeywordBlock& kb) { k.viscoelastic(kb, true); }},
      {"MAT_MOONEY-RIVLIN_RUBBER", [](F& k, const KeywordBlock& kb) { k.rubber(kb, false); }},
      {"MAT_MOONEY-RIVLIN_RUBBER_TITLE", [](F& k, const KeywordBlock& kb) { k.rubber(kb, true); }},
      {"MAT_027", [](F& k, const KeywordBlock& kb) { k.rubber(kb, false); }},
      {"MAT_027_TITLE", [](F& k, const KeywordBlock& kb) { k.rubber(kb, true); }},
      {"SET_PART_LIST",
       [](F& k, const KeywordBlock& kb) { k.id_set(kb, false, "part", kPartList, k.part_sets_); }},
      {"SET_PART_LIST_TITLE",
       [](F& k, const KeywordBlock& kb) { k.id_set(kb, true, "part", kPartList, k.part_sets_); }},
      {"SET_SHELL_LIST",
       [](F& k, const KeywordBlock& kb) { k.id_set(kb, false, "shell", kShellList, k.shell_sets_); }},
      {"SET_SHELL_LIST_TITLE",
       [](F& k, const KeywordBlock& kb) { k.id_set(kb, true, "shell", kShellList, k.shell_sets_); }},
      {"SET_SHELL",
       [](F& k, const KeywordBlock& kb) { k.id_set(kb, false, "shell", kShellList, k.shell_sets_); }},
      {"SET_SHELL_TITLE",
       [](F& k, const KeywordBlock& kb) { k.id_set(kb, true, "shell", kShellList, k.shell_sets_); }},
      {"SET_SEGMENT", [](F& k, const KeywordBlock& kb) { k.segment_set(kb, false); }},
      {"SET_SEGMENT_TITLE", [](F& k, const KeywordBlock& kb) { k.segment_set(kb, true); }},
      {"BOUNDARY_SPC_NODE", [](F& k, const KeywordBlock& kb) { k.spc(kb, false); }},
      {"BOUNDARY_SPC_SET", [](F& k, const KeywordBlock& kb) { k.spc(kb, true); }},
      {"LOAD_NODE_POINT", [](F& k, const KeywordBlock& kb) { k.point_load(kb, false); }},
      {"LOAD_NODE_SET", [](F& k, const KeywordBlock& kb) { k.point_load(kb, true); }},
      {"LOAD_SEGMENT", [](F& k, const KeywordBlock& kb) { k.pressure(kb, false); }},
      {"LOAD_SEGMENT_SET", [](F& k, const KeywordBlock& kb) { k.pressure(kb, true); }},
      {"BOUNDARY_PRESCRIBED_MOTION_NODE", [](F& k, const KeywordBlock& kb) { k.motion(kb, Target::Node); }},
      {"BOUNDARY_PRESCRIBED_MOTION_SET", [](F& k, const KeywordBlock& kb) { k.motion(kb, Target::NodeSet); }},
      {"BOUNDARY_PRESCRIBED_MOTION_RIGID", [](F& k, const KeywordBlock& kb) { k.motion(kb, Target::Rigid); }},
      {"INITIAL_VELOCITY", [](F& k, const KeywordBlock& kb) { k.velocity(kb); }},
      {"INITIAL_VELOCITY_GENERATION", [](F& k, const KeywordBlock& kb) { k.generation(kb); }},
      {"DAMPING_GLOBAL", [](F& k, const KeywordBlock& kb) { k.damping(kb); }},
      {"CONTROL_SUBCYCLE", [](F& k, const KeywordBlock& kb) { k.subcycle(kb); }},
      {"CONTROL_BULK_VISCOSITY", [](F& k, const KeywordBlock& kb) { k.bulk_viscosity(kb); }},
      {"SECTION_DISCRETE", [](F& k, const KeywordBlock& kb) { k.discrete_section(kb, false); }},
      {"SECTION_DISCRETE_TITLE", [](F& k, const KeywordBlock& kb) { k.discrete_section(kb, true); }},
      {"MAT_SPRING_ELASTIC",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, false, Spring::SpringElastic); }},
      {"MAT_SPRING_ELASTIC_TITLE",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, true, Spring::SpringElastic); }},
      {"MAT_S01",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, false, Spring::SpringElastic); }},
      {"MAT_S01_TITLE",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, true, Spring::SpringElastic); }},
      {"MAT_DAMPER_VISCOUS",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, false, Spring::DamperViscous); }},
      {"MAT_DAMPER_VISCOUS_TITLE",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, true, Spring::DamperViscous); }},
      {"MAT_S02",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, false, Spring::DamperViscous); }},
      {"MAT_S02_TITLE",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, true, Spring::DamperViscous); }},
      {"MAT_SPRING_NONLINEAR_ELASTIC",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, false, Spring::SpringNonlinearElastic); }},
      {"MAT_SPRING_NONLINEAR_ELASTIC_TITLE",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, true, Spring::SpringNonlinearElastic); }},
      {"MAT_S04",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, false, Spring::SpringNonlinearElastic); }},
      {"MAT_S04_TITLE",
       [](F& k, const KeywordBlock& kb) { k.discrete_material(kb, true, Spring::SpringNonlinearElastic); }},
      {"ELEMENT_DISCRETE", [](F& k, const KeywordBlock& kb) { k.discrete_elements(kb); }},
      {"DEMFEM_RIGID_SHAPE", [](F& k, const KeywordBlock& kb) { k.rigid_shape(kb); }},
      {"DEMFEM_SURFACE_STL", [](F& k, const KeywordBlock& kb) { k.surface_stl(kb); }},
  };
  return dispatch(*this, table, b);
}

int FemKeywords::shell_section_line(int64_t secid) const {
  for (const SectionCard& s : sections_)
    if (s.id == secid) return s.line;
  return 0;
}

const std::string& FemKeywords::shell_section_file(int64_t secid) const {
  for (const SectionCard& s : sections_)
    if (s.id == secid) return *s.file;
  return file_;
}

std::string FemKeywords::material_keyword(int64_t mid) const {
  for (const DiscreteMaterialCard& d : discrete_materials_)
    if (d.m.id == mid)
      return d.m.kind == fem::DiscreteMaterial::Kind::SpringElastic   ? "*MAT_SPRING_ELASTIC"
             : d.m.kind == fem::DiscreteMaterial::Kind::DamperViscous ? "*MAT_DAMPER_VISCOUS"
                                                                      : "*MAT_SPRING_NONLINEAR_ELASTIC";
  for (const MaterialCard& mc : materials_)
    if (mc.m.id == mid) switch (mc.m.kind) {
        case fem::MaterialKind::Rigid:
          return "*MAT_RIGID";
        case fem::MaterialKind::Rubber:
          return "*MAT_MOONEY-RIVLIN_RUBBER";
        default:
          return "*MAT_VISCOELASTIC";
      }
  return {};
}

void FemKeywords::shell_card(const KeywordBlock& b, const Card& c) {
  const Where w = at(b, c.line);
  const CardFields f(c, kShell, w);
  ShellCard s{};
  s.eid = f.integer(0, 0);
  if (s.eid <= 0) fail(w, "field EID must be a positive element id");
  auto element = [&] {
    return "element " + str(s.eid) + ": ";
  };  // only on an error: cards come by the million
  s.pid = f.integer(1, 0);
  if (s.pid <= 0) fail(w, element() + "field PID must be a positive part id");
  for (size_t k = 0; k < 4; ++k) s.n[k] = f.integer(2 + k, 0);
  for (size_t k = 0; k < 3; ++k)
    if (s.n[k] <= 0) fail(w, element() + "field N" + std::to_string(k + 1) + " must be a positive node id");
  if (s.n[3] < 0) fail(w, element() + "field N4 must be a node id, or 0 for a triangle");
  if (s.n[3] == 0) s.n[3] = s.n[2];  // a triangle
  for (size_t k = 6; k < 10; ++k)
    if (f.integer(k, 0) != 0)
      fail(w, element() + "fields N5-N8 (higher-order shells) are not supported; leave them blank");
  s.line = c.line;
  s.file = file_ptr(b);
  s.thickness = -1;
  s.thickness_keyword = b.name == "ELEMENT_SHELL_THICKNESS";
  shells_.push_back(s);
}

void FemKeywords::thickness_card(const KeywordBlock& b, const Card& c) {
  thickness_pending_ = false;
  const Where w = at(b, c.line);
  const CardFields f(c, kShellThickness, w);
  std::array<double, 4> t{};
  for (size_t k = 0; k < 4; ++k) {
    t[k] = f.real(k, 0.0);
    if (t[k] < 0.0)
      fail(w, "element " + str(shells_.back().eid) + ": field THIC" + std::to_string(k + 1) +
                  " must not be negative");
  }
  shells_.back().thickness = static_cast<int32_t>(shell_thickness_.size());
  shell_thickness_.push_back(t);
}

void FemKeywords::section(const KeywordBlock& b, bool titled) {
  const size_t stride = titled ? 3 : 2;
  if (b.cards.empty() || b.cards.size() % stride != 0)
    fail(at(b, b.line), std::string("expects ") + (titled ? "a title card, " : "") +
                            "card 1 (SECID, ELFORM, ...) and card 2 (T1, T2, T3, T4, ...) per section");
  for (size_t c = titled ? 1 : 0; c < b.cards.size(); c += stride) {
    const Where w1 = at(b, b.cards[c].line), w2 = at(b, b.cards[c + 1].line);
    const CardFields f(b.cards[c], kSection1, w1);
    SectionCard s{};
    s.id = f.integer(0, 0);
    s.line = b.cards[c].line;
    s.file = file_ptr(b);
    if (s.id <= 0) fail(w1, "field SECID must be a positive section id");
    const std::string sec = "section " + str(s.id) + ": ";
    if (shell_section_line(s.id) != 0) fail(w1, "section " + str(s.id) + " is defined twice");
    const int64_t elform = f.integer(1, 0);
    if (elform == 0 || elform == 2)
      s.formulation = fem::Formulation::BelytschkoTsay;
    else if (elform == 5 || elform == 9)
      s.formulation = fem::Formulation::Membrane;
    else
      fail(w1, sec + "ELFORM " + str(elform) +
                   " is not supported (2: Belytschko-Tsay shell; 5 or 9: membrane; 0 or blank means 2)");
    const double shrf = f.real(2, 0.0);
    if (shrf < 0.0) fail(w1, sec + "field SHRF must not be negative");
    s.params.shear_factor = shrf == 0.0 ? 5.0 / 6.0 : shrf;
    const int64_t nip = f.integer(3, 0);
    s.params.nip = nip == 0 ? 2 : static_cast<int>(nip);
    if (nip < 0 || nip > 10) fail(w1, sec + "field NIP must lie in 1..10 (0 or blank means 2)");
    if (f.integer(6, 0) != 0) fail(w1, sec + "ICOMP (composite layers) is not supported; leave it 0");
    if (f.real(5, 0.0) != 0.0) warn(w1, sec + "QR/IRID is ignored (Gauss points through the thickness)");
    const CardFields g(b.cards[c + 1], kSection2, w2);
    s.t[0] = g.real(0, 0.0);
    if (s.t[0] == 0.0) fail(w2, sec + "zero thickness: field T1 must be positive");
    if (s.t[0] < 0.0) fail(w2, sec + "field T1 (thickness) must be positive");
    for (size_t k = 1; k < 4; ++k) {
      s.t[k] = g.real(k, 0.0);
      if (s.t[k] < 0.0) fail(w2, sec + "field T" + std::to_string(k + 1) + " must not be negative");
      if (s.t[k] == 0.0) s.t[k] = s.t[0];
    }
    if (g.real(4, 0.0) != 0.0) warn(w2, sec + "NLOC is ignored (the reference surface is the mid-surface)");
    if (g.real(5, 0.0) != 0.0) warn(w2, sec + "MAREA is ignored (no non-structural mass)");
    sections_.push_back(s);
  }
}

void FemKeywords::hourglass(const KeywordBlock& b, bool titled) {
  const size_t first = titled ? 1 : 0;
  need_cards(b, first + 1);
  for (size_t c = first; c < b.cards.size(); ++c) {
    const Where w = at(b, b.cards[c].line);
    const CardFields f(b.cards[c], kHourglass, w);
    HourglassCard h{f.integer(0, 0), {}, b.cards[c].line};
    if (h.id <= 0) fail(w, "field HGID must be a positive hourglass id");
    const std::string hg = "hourglass " + str(h.id) + ": ";
    for (const HourglassCard& other : hourglasses_)
      if (other.id == h.id) fail(w, "hourglass " + str(h.id) + " is defined twice");
    const int64_t ihq = f.integer(1, 0);
    if (ihq < 0 || ihq > 5) fail(w, hg + "IHQ " + str(ihq) + " is not supported (1-5; 0 or blank means 4)");
    if (ihq != 0) h.hg.ihq = static_cast<int>(ihq);
    const double qm = f.real(2, 0.0);
    if (qm < 0.0) fail(w, hg + "field QM must not be negative");
    if (qm != 0.0) h.hg.qm = qm;
    hourglasses_.push_back(h);
  }
}

// *DEMFEM_RIGID_SHAPE (demfem extension): card 1 PID, TYPE (1 box, 2
// cylinder), XC, YC, ZC; card 2 the local z axis (the cylinder's axis) AZX,
// AZY, AZZ and the box's local x axis AXX, AXY, AXZ (blank: any normal to z);
// card 3 the box's LX, LY, LZ or the cylinder's RADIUS, LENGTH.
void FemKeywords::rigid_shape(const KeywordBlock& b) {
  need_cards(b, 3);
  static const std::vector<Field> c1 = {{"PID", 10}, {"TYPE", 10}, {"XC", 10}, {"YC", 10}, {"ZC", 10}};
  static const std::vector<Field> c2 = {{"AZX", 10}, {"AZY", 10}, {"AZZ", 10},
                                        {"AXX", 10}, {"AXY", 10}, {"AXZ", 10}};
  static const std::vector<Field> c3 = {{"L1", 10}, {"L2", 10}, {"L3", 10}};
  const Where w1 = at(b, b.cards[0].line), w2 = at(b, b.cards[1].line), w3 = at(b, b.cards[2].line);
  const CardFields f1(b.cards[0], c1, w1), f2(b.cards[1], c2, w2), f3(b.cards[2], c3, w3);
  ShapeCard sc{f1.integer(0, 0), {}, w1};
  if (sc.pid <= 0) fail(w1, "field PID must be a positive part id");
  const int64_t type = f1.integer(1, 0);
  if (type != 1 && type != 2) fail(w1, "field TYPE must be 1 (box) or 2 (cylinder)");
  fem::RigidShape& sh = sc.shape;
  sh.kind = type == 1 ? fem::RigidShape::Kind::Box : fem::RigidShape::Kind::Cylinder;
  sh.centre = {f1.real(2), f1.real(3), f1.real(4)};
  const Vec3 z{f2.real(0), f2.real(1), f2.real(2, 1.0)};
  if (!(norm(z) > 0.0)) fail(w2, "the axis (AZX, AZY, AZZ) has zero length");
  sh.axis_z = (1.0 / norm(z)) * z;
  Vec3 x{f2.real(3), f2.real(4), f2.real(5)};
  x -= dot(x, sh.axis_z) * sh.axis_z;
  if (!(norm(x) > 1e-12)) {  // any direction normal to the axis
    const Vec3 e = std::abs(sh.axis_z.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    x = e - dot(e, sh.axis_z) * sh.axis_z;
  }
  sh.axis_x = (1.0 / norm(x)) * x;
  const std::string what = "*DEMFEM_RIGID_SHAPE of part " + str(sc.pid) + ": ";
  if (type == 1) {
    sh.size = {f3.real(0), f3.real(1), f3.real(2)};
    if (!(sh.size.x > 0.0 && sh.size.y > 0.0 && sh.size.z > 0.0))
      fail(w3, what + "the box's LX, LY, LZ must be positive");
  } else {
    sh.radius = f3.real(0);
    sh.length = f3.real(1);
    if (!(sh.radius > 0.0 && sh.length > 0.0))
      fail(w3, what + "the cylinder's RADIUS and LENGTH must be positive");
  }
  shapes_.push_back(sc);
}

void FemKeywords::add_material(const MaterialCard& mc) {
  for (const MaterialCard& other : materials_)
    if (other.m.id == mc.m.id) fail(mc.where, "material " + str(mc.m.id) + " is defined twice");
  materials_.push_back(mc);
}

CardFields FemKeywords::material_card(const KeywordBlock& b, bool titled, size_t cards, const Layout& layout,
                                      fem::MaterialKind kind, MaterialCard& mc) {
  const size_t first = titled ? 1 : 0;
  need_cards(b, first + 1);
  if (b.cards.size() > first + cards) fail(at(b, b.cards[first + cards].line), "unexpected extra card");
  mc.where = at(b, b.cards[first].line);
  CardFields f(b.cards[first], layout, mc.where);
  mc.m.kind = kind;
  mc.m.id = f.integer(0, 0);
  if (mc.m.id <= 0) fail(mc.where, "field MID must be a positive material id");
  mc.m.density = f.real(1, 0.0);
  return f;
}

void FemKeywords::rigid(const KeywordBlock& b, bool titled) {
  const size_t first = titled ? 1 : 0;
  MaterialCard mc;
  const CardFields f = material_card(b, titled, 3, kRigid1, fem::MaterialKind::Rigid, mc);
  const Where& w = mc.where;
  fem::Material& m = mc.m;
  const std::string mat = "material " + str(m.id) + ": ";
  m.youngs = f.real(2, 0.0);
  m.poisson = f.real(3, 0.0);
  if (FieldCheck e = m.check()) fail(w, mat + "field " + e->field + " " + e->rule);
  if (b.cards.size() > first + 1) {
    const Where w2 = at(b, b.cards[first + 1].line);
    const CardFields g(b.cards[first + 1], kRigid2, w2);
    const int64_t cmo = g.integer(0, 0);
    if (cmo == -1) fail(w2, mat + "CMO = -1 (constraints in local axes) is not supported; use 0 or 1");
    if (cmo != 0 && cmo != 1) fail(w2, mat + "field CMO must be 0 (free) or 1 (constraints in global axes)");
    if (cmo == 1) {
      const int64_t con1 = g.integer(1, 0), con2 = g.integer(2, 0);
      if (con1 < 0 || con1 > 7) fail(w2, mat + "field CON1 must lie in 0..7");
      if (con2 < 0 || con2 > 7) fail(w2, mat + "field CON2 must lie in 0..7");
      m.cmo = 1;
      m.con1 = static_cast<int>(con1);
      m.con2 = static_cast<int>(con2);
    }
  }
  add_material(mc);
}

void FemKeywords::viscoelastic(const KeywordBlock& b, bool titled) {
  MaterialCard mc;
  const CardFields f = material_card(b, titled, 1, kVisco, fem::MaterialKind::Viscoelastic, mc);
  fem::Material& m = mc.m;
  const std::string mat = "material " + str(m.id) + ": ";
  m.bulk = f.real(2, 0.0);
  m.g0 = f.real(3, 0.0);
  m.gi = f.real(4, 0.0);
  m.beta = f.real(5, 0.0);
  if (FieldCheck e = m.check()) fail(mc.where, mat + "field " + e->field + " " + e->rule);
  const fem::Material::Moduli e0 = fem::Material::from_bulk_shear(m.bulk, m.g0);
  m.youngs = e0.youngs;
  m.poisson = e0.poisson;
  add_material(mc);
}

// *MAT_MOONEY-RIVLIN_RUBBER: card 1 MID, RO, PR, A, B, REF; card 2 (SGL, SW,
// ST, LCID: LS-DYNA's fit of A and B to a uniaxial test) may be given blank.
void FemKeywords::rubber(const KeywordBlock& b, bool titled) {
  const size_t first = titled ? 1 : 0;
  MaterialCard mc;
  const CardFields f = material_card(b, titled, 2, kRubber1, fem::MaterialKind::Rubber, mc);
  const Where& w = mc.where;
  fem::Material& m = mc.m;
  const std::string mat = "material " + str(m.id) + ": ";
  m.poisson = f.real(2, 0.0);
  m.mooney_rivlin_a = f.real(3, 0.0);
  m.mooney_rivlin_b = f.real(4, 0.0);
  if (f.real(5, 0.0) != 0.0) fail(w, mat + "field REF (a reference geometry) is not supported; leave it 0");
  if (b.cards.size() > first + 1) {
    const Where w2 = at(b, b.cards[first + 1].line);
    const CardFields g(b.cards[first + 1], kRubber2, w2);
    if (g.integer(3, 0) != 0)
      fail(w2, mat + "field LCID (fitting A and B to a test curve) is not supported; give A and B");
  }
  if (FieldCheck e = m.check()) fail(w, mat + "field " + e->field + " " + e->rule);
  m.youngs = 6.0 * (m.mooney_rivlin_a + m.mooney_rivlin_b);
  add_material(mc);
}

// *SET_PART_LIST, *SET_SHELL_LIST: card 1 SID (DA1..DA4, SOLVER ignored),
// then cards of eight ids.
void FemKeywords::id_set(const KeywordBlock& b, bool titled, const std::string& kind, const Layout& layout,
                         std::map<int64_t, std::vector<int64_t>>& sets) {
  const size_t first = titled ? 1 : 0;
  need_cards(b, first + 1);
  const Where w = at(b, b.cards[first].line);
  const int64_t sid = CardFields(b.cards[first], kSetHeader, w).integer(0, 0);
  if (sid <= 0) fail(w, "field SID must be a positive set id");
  if (sets.count(sid)) fail(w, kind + " set " + str(sid) + " is defined twice");
  std::vector<int64_t>& ids = sets[sid];
  for (size_t c = first + 1; c < b.cards.size(); ++c) {
    const CardFields f(b.cards[c], layout, at(b, b.cards[c].line));
    for (size_t q = 0; q < layout.size(); ++q)
      if (const int64_t id = f.integer(q, 0); id > 0) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

void FemKeywords::segment_set(const KeywordBlock& b, bool titled) {
  const size_t first = titled ? 1 : 0;
  need_cards(b, first + 1);
  const Where w = at(b, b.cards[first].line);
  const int64_t sid = CardFields(b.cards[first], kSetHeader, w).integer(0, 0);
  if (sid <= 0) fail(w, "field SID must be a positive set id");
  if (segment_sets_.count(sid)) fail(w, "segment set " + str(sid) + " is defined twice");
  SegmentSet& set = segment_sets_[sid];
  set.where = w;
  for (size_t c = first + 1; c < b.cards.size(); ++c) {
    const Where wc = at(b, b.cards[c].line);
    const CardFields f(b.cards[c], kSegment, wc);
    std::array<int64_t, 4> n{};
    for (size_t k = 0; k < 4; ++k) n[k] = f.integer(k, 0);
    if (n[0] <= 0 || n[1] <= 0 || n[2] <= 0)
      fail(wc, "a segment needs node ids N1, N2, N3 (N4 0: a triangle)");
    if (n[3] == 0) n[3] = n[2];
    set.segments.push_back(n);
  }
}

void FemKeywords::spc(const KeywordBlock& b, bool set) {
  need_cards(b, 1);
  const Layout& layout = set ? kSpcSet : kSpcNode;
  for (const Card& c : b.cards) {
    const Where w = at(b, c.line);
    const CardFields f(c, layout, w);
    SpcCard s{f.integer(0, 0), set, 0u, w};
    if (s.id <= 0) fail(w, std::string("field ") + layout[0].name + " must be a positive id");
    if (f.integer(1, 0) != 0) fail(w, "field CID (local axes) is not supported; leave it 0");
    for (size_t k = 0; k < 6; ++k) {
      const int64_t dof = f.integer(2 + k, 0);
      if (dof != 0 && dof != 1) fail(w, std::string("field ") + layout[2 + k].name + " must be 0 or 1");
      if (dof == 1) s.fixed |= 1u << k;
    }
    spcs_.push_back(std::move(s));
  }
}

void FemKeywords::point_load(const KeywordBlock& b, bool set) {
  need_cards(b, 1);
  const Layout& layout = set ? kLoadSet : kLoadNode;
  for (const Card& c : b.cards) {
    const Where w = at(b, c.line);
    const CardFields f(c, layout, w);
    PointLoadCard p{f.integer(0, 0), set, 0, f.integer(2, 0), f.real(3, 1.0), w};
    if (p.id <= 0) fail(w, std::string("field ") + layout[0].name + " must be a positive id");
    const int64_t dof = f.integer(1, 0);
    if (!valid_dof(dof))
      fail(w, "DOF " + str(dof) + " is not supported (1-3: force along x, y, z; 5-7: moment about x, y, z)");
    p.dof = static_cast<int>(dof);
    if (p.lcid < 0) fail(w, "field LCID must not be negative");
    if (f.integer(4, 0) != 0) fail(w, "field CID (local axes) is not supported; leave it 0");
    point_loads_.push_back(std::move(p));
  }
}

void FemKeywords::pressure(const KeywordBlock& b, bool set) {
  need_cards(b, 1);
  for (const Card& c : b.cards) {
    const Where w = at(b, c.line);
    PressureCard p{};
    p.where = w;
    if (set) {
      const CardFields f(c, kLoadSegmentSet, w);
      p.ssid = f.integer(0, 0);
      p.lcid = f.integer(1, 0);
      p.sf = f.real(2, 1.0);
      p.at = f.real(3, 0.0);
      if (p.ssid <= 0) fail(w, "field SSID must be a positive segment set id");
      if (f.real(4, 0.0) != 0.0) fail(w, "field DT (death time) is not supported; leave it 0");
    } else {
      const CardFields f(c, kLoadSegment, w);
      p.lcid = f.integer(0, 0);
      p.sf = f.real(1, 1.0);
      p.at = f.real(2, 0.0);
      for (size_t k = 0; k < 4; ++k) p.n[k] = f.integer(3 + k, 0);
      if (p.n[0] <= 0 || p.n[1] <= 0 || p.n[2] <= 0)
        fail(w, "a segment needs node ids N1, N2, N3 (N4 0: a triangle)");
      if (p.n[3] == 0) p.n[3] = p.n[2];
      if (f.integer(7, 0) != 0) fail(w, "field N5 (higher-order segments) is not supported; leave it blank");
    }
    if (p.lcid < 0) fail(w, "field LCID must not be negative");
    pressures_.push_back(std::move(p));
  }
}

void FemKeywords::motion(const KeywordBlock& b, Target target) {
  need_cards(b, 1);
  for (const Card& c : b.cards) {
    const Where w = at(b, c.line);
    const CardFields f(c, kMotion, w);
    MotionCard m{target,         f.integer(0, 0), 0, 0, f.integer(3, 0), f.real(4, 1.0),
                 f.real(7, 0.0), f.real(6, 0.0),  w};
    if (m.id <= 0)
      fail(w, std::string("field TYPEID must be a positive ") +
                  (target == Target::Node      ? "node"
                   : target == Target::NodeSet ? "node set"
                                               : "part") +
                  " id");
    const int64_t dof = f.integer(1, 0), vad = f.integer(2, 0);
    if (!valid_dof(dof))
      fail(w,
           "DOF " + str(dof) + " is not supported (1-3: translation x, y, z; 5-7: rotation about x, y, z)");
    if (vad < 0 || vad > 2)
      fail(w, "VAD " + str(vad) + " is not supported (0: velocity, 1: acceleration, 2: displacement)");
    m.dof = static_cast<int>(dof);
    m.vad = static_cast<int>(vad);
    if (m.lcid <= 0) fail(w, "field LCID is required: the *DEFINE_CURVE of the motion");
    if (m.death == 0.0) m.death = 1e28;
    if (!(m.death > m.birth)) fail(w, "field DEATH must be later than BIRTH");
    motions_.push_back(std::move(m));
  }
}

void FemKeywords::velocity(const KeywordBlock& b) {
  need_cards(b, 2);
  size_t c = 0;
  while (c < b.cards.size()) {
    const Where w = at(b, b.cards[c].line);
    const CardFields f(b.cards[c], kVelocity1, w);
    VelocitySetCard v{};
    v.where = w;
    v.nsid = f.integer(0, 0);
    v.nsidex = f.integer(1, 0);
    v.irigid = f.integer(3, 0) != 0;
    if (v.nsid < 0 || v.nsidex < 0) fail(w, "fields NSID and NSIDEX must not be negative");
    if (f.integer(2, 0) != 0) fail(w, "field BOXID is not supported; leave it 0");
    if (f.integer(4, 0) != 0) fail(w, "field ICID (local axes) is not supported; leave it 0");
    const size_t cards = v.nsidex > 0 ? 3 : 2;
    if (c + cards > b.cards.size())
      fail(w,
           std::string("expects card 2 (VX, ..., VZR)") + (cards == 3 ? " and card 3 (VXE, ..., VZRE)" : ""));
    const CardFields g(b.cards[c + 1], kVelocity2, at(b, b.cards[c + 1].line));
    v.v = {g.real(0), g.real(1), g.real(2)};
    v.w = {g.real(3), g.real(4), g.real(5)};
    if (cards == 3) {
      const CardFields h(b.cards[c + 2], kVelocity3, at(b, b.cards[c + 2].line));
      v.ve = {h.real(0), h.real(1), h.real(2)};
      v.we = {h.real(3), h.real(4), h.real(5)};
    }
    velocities_.push_back(std::move(v));
    c += cards;
  }
}

void FemKeywords::generation(const KeywordBlock& b) {
  need_cards(b, 2);
  if (b.cards.size() % 2 != 0)
    fail(at(b, b.line), "expects card 1 (ID, STYP, ...) and card 2 (XC, ...) per entry");
  for (size_t c = 0; c < b.cards.size(); c += 2) {
    const Where w = at(b, b.cards[c].line), w2 = at(b, b.cards[c + 1].line);
    const CardFields f(b.cards[c], kGeneration1, w);
    const CardFields h(b.cards[c + 1], kGeneration2, w2);
    GenerationCard g{};
    g.where = w;
    g.id = f.integer(0, 0);
    const int64_t styp = f.integer(1, 0);
    g.omega = f.real(2, 0.0);
    g.v = {f.real(3), f.real(4), f.real(5)};
    if (g.id < 0) fail(w, "field ID must not be negative (0: every node)");
    if (g.id > 0 && (styp < 1 || styp > 3))
      fail(w, "field STYP must be 1 (part set), 2 (part) or 3 (node set)");
    g.styp = static_cast<int>(styp);
    if (f.integer(7, 0) != 0) fail(w, "field ICID (local axes) is not supported; leave it 0");
    g.c = {h.real(0), h.real(1), h.real(2)};
    const Vec3 n{h.real(3), h.real(4), h.real(5)};
    const double len = norm(n);
    if (g.omega != 0.0 && !(len > 0.0)) fail(w2, "the axis (NX, NY, NZ) has zero length");
    g.n = len > 0.0 ? (1.0 / len) * n : Vec3{};
    if (h.integer(6, 0) != 0)
      fail(w2, "field PHASE = 1 (after dynamic relaxation) is not supported; leave it 0");
    g.irigid = h.integer(7, 0) != 0;
    generations_.push_back(std::move(g));
  }
}

void FemKeywords::damping(const KeywordBlock& b) {
  need_cards(b, 1);
  if (b.cards.size() > 1) fail(at(b, b.cards[1].line), "unexpected extra card");
  if (!dampings_.empty()) fail(at(b, b.line), "*DAMPING_GLOBAL is given twice");
  const Where w = at(b, b.cards[0].line);
  const CardFields f(b.cards[0], kDamping, w);
  DampingCard d{f.integer(0, 0), f.real(1, 0.0), w};
  if (d.lcid < 0) fail(w, "field LCID must not be negative");
  if (d.value < 0.0) fail(w, "field VALDMP must not be negative");
  for (size_t k = 2; k < 8; ++k)
    if (f.real(k, 0.0) != 0.0) {
      warn(w, "fields STX, STY, STZ, SRX, SRY, SRZ are ignored (the damping acts on every direction)");
      break;
    }
  dampings_.push_back(std::move(d));
}

// *CONTROL_SUBCYCLE (no card: K = 16, LS-DYNA's default). Its rule is
// fem::Subcycle::check's.
void FemKeywords::subcycle(const KeywordBlock& b) {
  if (subcycle_given_) fail(at(b, b.line), "*CONTROL_SUBCYCLE is given twice");
  subcycle_given_ = true;
  subcycle_.ratio = 16;
  if (b.cards.empty()) return;
  if (b.cards.size() > 1) fail(at(b, b.cards[1].line), "unexpected extra card");
  const Where w = at(b, b.cards[0].line);
  const CardFields f(b.cards[0], kSubcycle, w);
  subcycle_.ratio = f.integer(0, 16);
  if (subcycle_.ratio == 0) subcycle_.ratio = 16;  // 0: the default, as LS-DYNA reads it
  if (f.integer(1, 0) != 0)
    fail(w,
         "field L (the rigid bodies' ratio) is not supported; leave it blank: rigid bodies, shells and "
         "contacts act every step, only membranes are subcycled");
  check(w, subcycle_.check());
}

// *CONTROL_BULK_VISCOSITY: Q1, Q2 (blank: 1.5, 0.06) and TYPE. demfem has no
// solid elements: TYPE 1 or -1 (solids) is read and acts on nothing; TYPE
// -2 puts the standard bulk viscosity on the Belytschko-Tsay shells too, as
// LS-DYNA does (fem::BulkViscosity, whose rule the values pass).
void FemKeywords::bulk_viscosity(const KeywordBlock& b) {
  if (bulk_viscosity_given_) fail(at(b, b.line), "*CONTROL_BULK_VISCOSITY is given twice");
  bulk_viscosity_given_ = true;
  if (b.cards.empty()) return;
  if (b.cards.size() > 1) fail(at(b, b.cards[1].line), "unexpected extra card");
  const Where w = at(b, b.cards[0].line);
  const CardFields f(b.cards[0], kBulkViscosity, w);
  const double q1 = f.real(0, 0.0), q2 = f.real(1, 0.0);
  bulk_viscosity_.q1 = q1 == 0.0 ? 1.5 : q1;  // 0 or blank: the default, as LS-DYNA reads it
  bulk_viscosity_.q2 = q2 == 0.0 ? 0.06 : q2;
  const int64_t type = f.integer(2, 1);
  if (type != 1 && type != -1 && type != -2 && type != 0)
    fail(w, "field TYPE must be 1 or -1 (solids: demfem has none) or -2 (solids and shells), not " +
                std::to_string(type));
  bulk_viscosity_.shells = type == -2;
  if (type != -2)
    warn(w, "TYPE " + std::to_string(type == 0 ? 1 : type) +
                " puts bulk viscosity on solid elements, which demfem has none of: no effect (TYPE -2: on "
                "the shells)");
  if (f.integer(3, 0) != 0 || f.integer(4, 0) != 0)
    warn(w, "fields BTYPE and TSTYPE are ignored (demfem has no beams or thick shells)");
  check(w, bulk_viscosity_.check());
}

}  // namespace demfem::io
