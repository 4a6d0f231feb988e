// Reading the run's own keywords (run_keywords.hpp).
#include "run_keywords.hpp"

namespace demfem::io {
namespace {

const Layout kTermination = {{"ENDTIM", 10}, {"ENDCYC", 10}, {"DTMIN", 10}, {"ENDENG", 10}, {"ENDMAS", 10}};
const Layout kTimestep = {{"DTINIT", 10}, {"TSSFAC", 10}, {"ISDO", 10},  {"TSLIMT", 10},
                          {"DT2MS", 10},  {"LCTM", 10},   {"ERODE", 10}, {"MS1ST", 10}};
const Layout kBodyLoad = {{"LCID", 10}, {"SF", 10}, {"LCIDDR", 10}, {"XC", 10},
                          {"YC", 10},   {"ZC", 10}, {"CID", 10}};
const Layout kCurve = {{"LCID", 10}, {"SIDR", 10}, {"SFA", 10},   {"SFO", 10},
                       {"OFFA", 10}, {"OFFO", 10}, {"DATTYP", 10}};
const Layout kCurvePoint = {{"A", 20}, {"O", 20}};
const Layout kDatabase = {{"DT", 10}, {"BINARY", 10}, {"LCUR", 10}, {"IOOPT", 10}};
const Layout kRunrsf = {{"CYCL", 10}, {"NR", 10}, {"BEAM", 10}, {"NPLTC", 10}, {"PSETID", 10}};
const Layout kRegion1 = {{"ID", 10}, {"TYPE", 10}, {"DT", 10}};
const Layout kRegion2 = {{"X1", 10}, {"Y1", 10}, {"Z1", 10}, {"X2", 10}, {"Y2", 10}, {"Z2", 10}, {"R", 10}};

}  // namespace

bool RunKeywords::read(const KeywordBlock& b) {
  using R = RunKeywords;
  static const std::vector<KeywordEntry<R>> table = {
      {"TITLE",
       [](R& k, const KeywordBlock& kb) {
         if (!kb.cards.empty()) k.model_.title = kb.cards[0].text;
       }},
      {"CONTROL_TERMINATION", [](R& k, const KeywordBlock& kb) { k.termination(kb); }},
      {"CONTROL_TIMESTEP", [](R& k, const KeywordBlock& kb) { k.timestep(kb); }},
      {"DATABASE_GLSTAT", [](R& k, const KeywordBlock& kb) { k.database(kb, k.model_.output.glstat_dt); }},
      {"DATABASE_BINARY_D3PLOT",
       [](R& k, const KeywordBlock& kb) { k.database(kb, k.model_.output.d3plot_dt); }},
      {"DEFINE_CURVE", [](R& k, const KeywordBlock& kb) { k.curve(kb, false); }},
      {"DEFINE_CURVE_TITLE", [](R& k, const KeywordBlock& kb) { k.curve(kb, true); }},
      {"LOAD_BODY_X", [](R& k, const KeywordBlock& kb) { k.body_load(kb, 0); }},
      {"LOAD_BODY_Y", [](R& k, const KeywordBlock& kb) { k.body_load(kb, 1); }},
      {"LOAD_BODY_Z", [](R& k, const KeywordBlock& kb) { k.body_load(kb, 2); }},
      {"DEMFEM_MEASURE_REGION", [](R& k, const KeywordBlock& kb) { k.measure_region(kb); }},
      {"DATABASE_BINARY_RUNRSF", [](R& k, const KeywordBlock& kb) { k.runrsf(kb); }},
  };
  return dispatch(*this, table, b);
}

void RunKeywords::termination(const KeywordBlock& b) {
  need_cards(b, 1);
  const CardFields f = fields(b, 0, kTermination);
  const Where w = at(b, b.cards[0].line);
  TimeControl& time = model_.time;
  time.end_time = f.real(0);
  if (!(time.end_time > 0.0)) fail(w, "field ENDTIM must be positive");
  time.end_cycle = f.integer(1, 0);
  time.dtmin = f.real(2, 0.0);
  check(w, time.check());
  for (size_t k : {size_t{3}, size_t{4}})
    if (f.real(k, 0.0) != 0.0)
      model_.warnings.push_back(w.prefix() + "field " + kTermination[k].name +
                                " is ignored (demfem has no energy or mass-scaling termination)");
}

void RunKeywords::timestep(const KeywordBlock& b) {
  need_cards(b, 1);
  const CardFields f = fields(b, 0, kTimestep);
  TimeControl& time = model_.time;
  time.dtinit = f.real(0, 0.0);
  const double tssfac = f.real(1, 0.0);
  time.tssfac = tssfac == 0.0 ? 0.9 : tssfac;  // 0 or blank: the default
  check(at(b, b.cards[0].line), time.check());
}

void RunKeywords::database(const KeywordBlock& b, double& dt) {
  need_cards(b, 1);
  const CardFields f = fields(b, 0, kDatabase);
  dt = f.real(0, 0.0);
  if (dt < 0.0) fail(at(b, b.cards[0].line), "field DT must not be negative");
}

// *DATABASE_BINARY_RUNRSF: CYCL, NR (BEAM, NPLTC, PSETID of LS-DYNA's card
// have no meaning here: refused when set, so nothing is silently dropped).
void RunKeywords::runrsf(const KeywordBlock& b) {
  need_cards(b, 1);
  at_most_cards(b, 1);
  const CardFields f = fields(b, 0, kRunrsf);
  const Where w = at(b, b.cards[0].line);
  world::OutputSchedule& out = model_.output;
  out.checkpoint_every = f.integer(0, 0);
  out.checkpoint_keep = f.integer(1, 0);
  if (out.checkpoint_keep == 0) out.checkpoint_keep = 1;  // blank or 0: LS-DYNA's default
  if (out.checkpoint_every == 0) fail(w, "field CYCL must be a positive number of steps between checkpoints");
  for (size_t k = 2; k < kRunrsf.size(); ++k)
    if (f.integer(k, 0) != 0)
      fail(w, "field " + std::string(kRunrsf[k].name) +
                  " is not supported (a checkpoint holds the whole state); leave it blank");
  check(w, out.check());
}

// *DEMFEM_MEASURE_REGION (demfem extension): card 1 ID, TYPE (1 box, 2
// cylinder), DT; card 2 X1, Y1, Z1, X2, Y2, Z2, R. Its rules are
// MeasureRegion::check's.
void RunKeywords::measure_region(const KeywordBlock& b) {
  need_cards(b, 2);
  at_most_cards(b, 2);
  const CardFields f1 = fields(b, 0, kRegion1), f2 = fields(b, 1, kRegion2);
  MeasureRegion r;
  r.id = f1.integer(0, 0);
  const int64_t type = f1.integer(1, 1);
  r.shape = static_cast<MeasureRegion::Shape>(type == 1 || type == 2 ? type : 0);
  r.dt = f1.real(2, 0.0);
  r.a = {f2.real(0), f2.real(1), f2.real(2)};
  r.b = {f2.real(3), f2.real(4), f2.real(5)};
  r.radius = f2.real(6, 0.0);
  if (FieldCheck e = r.check()) {  // said on the card of its field
    const bool first = e->field == "ID" || e->field == "TYPE" || e->field == "DT";
    check(at(b, b.cards[first ? 0 : 1].line), e, "region " + str(r.id) + ": ");
  }
  model_.measure_regions.push_back(r);
}

void RunKeywords::curve(const KeywordBlock& b, bool titled) {
  const size_t first = titled ? 1 : 0;
  need_cards(b, first + 1);
  const CardFields h = fields(b, first, kCurve);
  const Where w = at(b, b.cards[first].line);
  Curve c;
  c.id = h.integer(0, 0);
  if (c.id <= 0) fail(w, "field LCID must be a positive curve id");
  double sfa = h.real(2, 1.0), sfo = h.real(3, 1.0);
  if (sfa == 0.0) sfa = 1.0;
  if (sfo == 0.0) sfo = 1.0;
  const double offa = h.real(4, 0.0), offo = h.real(5, 0.0);
  for (size_t k = first + 1; k < b.cards.size(); ++k) {
    const CardFields p = fields(b, k, kCurvePoint);
    const double a = sfa * (p.real(0) + offa);
    if (!c.abscissa.empty() && !(a > c.abscissa.back()))
      fail(at(b, b.cards[k].line), "curve " + str(c.id) + ": abscissae must increase");
    c.abscissa.push_back(a);
    c.ordinate.push_back(sfo * (p.real(1) + offo));
  }
  if (c.abscissa.empty()) fail(w, "curve " + str(c.id) + " has no points");
  for (const Curve& other : model_.loading.curves)
    if (other.id == c.id) fail(w, "curve " + str(c.id) + " is defined twice");
  model_.loading.curves.push_back(std::move(c));
}

void RunKeywords::body_load(const KeywordBlock& b, int axis) {
  need_cards(b, 1);
  const CardFields f = fields(b, 0, kBodyLoad);
  body_cards_.push_back({axis, f.integer(0, 0), f.real(1, 1.0), at(b, b.cards[0].line)});
}

void RunKeywords::build() {
  for (const BodyLoadCard& bc : body_cards_)
    model_.loading.body_loads.push_back(
        {bc.axis, bc.lcid == 0 ? -1 : curve_index(model_.loading.curves, bc.lcid, bc.where), bc.sf});
}

void RunKeywords::require_end_time() const {
  if (!(model_.time.end_time > 0.0))
    throw Error(Status::InvalidInput, file_ + ": *CONTROL_TERMINATION with a positive ENDTIM is required");
}

}  // namespace demfem::io
