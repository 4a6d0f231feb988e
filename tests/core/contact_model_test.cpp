// Checks core/include/demfem/core/contact_model.hpp (and make_contact_model
// in core/src/contact_model.cpp): one call of evaluate() for set inputs, for
// each combination of sub-models, against the force, torque, elastic energy
// and history worked out from the laws' formulas (docs/contact_laws.md).
//
// The contact: normal n = z, overlap d = 2e-5 m, R* = 5e-4 m, m* = 2e-6 kg,
// approaching at vn = -0.1 m/s, slipping at vt = (0.05, 0, 0) m/s, relative
// spin w = (0, 3, 2) rad/s, dt = 1e-6 s; linear law: k r = 5e3 N/m on each
// side, NORMK 0.01, SHEARK 2/7; Hertz law: Y* = 5.4945e6 Pa, G* = 1.1312e6 Pa.
#include "demfem/core/contact_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace demfem {
namespace {

constexpr double kD = 2e-5, kR = 5e-4, kM = 2e-6, kVn = -0.1, kDt = 1e-6;
constexpr double kKr = 5e3, kNormk = 0.01, kShearK = 2.0 / 7.0;
constexpr double kY = 5.494505494505494e6, kG = 1.1312217194570135e6;
const Vec3 kN{0, 0, 1}, kVt{0.05, 0, 0}, kW{0, 3, 2};

ContactInput input() {
  ContactInput in;
  in.n = kN;
  in.overlap = kD;
  in.r_eff = kR;
  in.m_eff = kM;
  in.vn = kVn;
  in.r_i = in.r_j = 2.0 * kR;
  in.kr_i = in.kr_j = kKr;
  in.w_rel = kW;
  // a contact already on (not its first step) at a steady vn
  in.first = false;
  in.vn_prev = kVn;
  return in;
}

// The normal velocity the linear law's dashpot takes (law/dashpot_step.hpp):
// at a steady vn, half a step of the spring's change over the drift,
// `tangent` (-vn dt).
double vn_end(double tangent) { return kVn + 0.5 * kDt * tangent * (-kVn * kDt) / kM; }

struct History {
  Vec3 shear, roll;
  double twist = 0.0;
};

PairCoefficients coefficients(double fric, double fricr, double frict, double ndamp, double tdamp,
                              double cor) {
  PairCoefficients c;
  c.fric = fric;
  c.fricr = fricr;
  c.frict = frict;
  c.ndamp = ndamp;
  c.tdamp = tdamp;
  c.beta = law::hertz_beta(cor);
  return c;
}

template <NormalLaw L>
ContactForces call(const ContactModel& m, const ContactOptions& on, History& h, ContactInput in = input()) {
  return evaluate<L>(
      m, on, in, [] { return kVt; }, &h.shear, &h.roll, &h.twist, 0, kDt, true);
}

void expect_vec(const Vec3& got, const Vec3& want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

// The linear law's springs and dashpots for the contact above.
constexpr double kKn = kKr * kKr / (2.0 * kKr) * kNormk;  // 25 N/m
double crit(double k) { return 2.0 * std::sqrt(kM * k); }

TEST(ContactModel, LinearNormalAloneIsSpringAndDashpot) {
  const ContactModel m = make_contact_model(coefficients(0, 0, 0, 0.3, 0.2, 1.0), kNormk, kShearK, kY, kG);
  History h;
  const ContactForces f = call<NormalLaw::Linear>(m, {}, h);
  // Fn = Kn d - NDAMP 2 sqrt(m* Kn) vn = 25 * 2e-5 + 0.3 * 2 sqrt(5e-5) * 0.1 = 5e-4 + 4.2426e-4
  const double fn_half = kKn * kD - 0.3 * crit(kKn) * kVn;
  EXPECT_NEAR(fn_half, 9.242640687119285e-4, 1e-16);
  // the dashpot at the end of the step: vn_end = vn + dt/2 Kn (-vn dt) / m*
  const double fn = kKn * kD - 0.3 * crit(kKn) * vn_end(kKn);
  EXPECT_NEAR(f.fn, fn, 1e-16);
  expect_vec(f.force, fn * kN, 1e-16);
  EXPECT_NEAR(f.energy_n, 0.5 * kKn * kD * kD, 1e-24);  // 5e-9 J
  EXPECT_EQ(f.energy_t, 0.0);
  expect_vec(f.ft, {}, 0.0);
  expect_vec(h.shear, {}, 0.0);  // the springs are left alone
  expect_vec(h.roll, {}, 0.0);
  EXPECT_EQ(h.twist, 0.0);
}

TEST(ContactModel, FirstStepOfALinearContactWeightsItsDashpot) {
  const ContactModel m = make_contact_model(coefficients(0, 0, 0, 0.3, 0.2, 1.0), kNormk, kShearK, kY, kG);
  History h;
  ContactInput in = input();
  in.first = true;
  in.vn_prev = 123.0;              // not read on a first step
  in.overlap = 0.25 * -kVn * kDt;  // touched a quarter of a drift ago: weight 3/4
  const ContactForces f = call<NormalLaw::Linear>(m, {}, h, in);
  // the spring's whole force is its change: vn_end = vn + dt/2 Kn d / m*
  const double vn1 = kVn + 0.5 * kDt * kKn * in.overlap / kM;
  EXPECT_NEAR(f.fn, kKn * in.overlap - 0.75 * 0.3 * crit(kKn) * vn1, 1e-18);
  // Hertz's dashpot vanishes at first touch: no weight, and the half-step
  // velocity (COR 0.5)
  const ContactModel mh = make_contact_model(coefficients(0, 0, 0, 0.3, 0.2, 0.5), kNormk, kShearK, kY, kG);
  const ContactForces hz = call<NormalLaw::Hertz>(mh, {}, h, in);
  const double a = std::sqrt(kR * in.overlap);
  const double kn = 4.0 / 3.0 * kY * a;
  const double gn = -2.0 * std::sqrt(5.0 / 6.0) * law::hertz_beta(0.5) * std::sqrt(2.0 * kY * a * kM);
  ASSERT_GT(gn, 0.0);
  EXPECT_NEAR(hz.fn, kn * in.overlap - gn * kVn, 1e-18);
}

TEST(ContactModel, LinearExitForceCompletesTheLastDashpot) {
  const ContactModel m = make_contact_model(coefficients(0, 0, 0, 0.3, 0.2, 1.0), kNormk, kShearK, kY, kG);
  // separating at 0.1 m/s, a quarter drift apart: in contact 3/4 of the
  // drift, so 1/4 of the dashpot force Dn vn more, pulling back
  const double fe = linear_exit_force(m, kKr, kKr, kM, 0.25 * 0.1 * kDt, 0.1, kDt);
  EXPECT_NEAR(fe, -0.25 * 0.3 * crit(kKn) * 0.1, 1e-18);
  // undamped, approaching or far apart: nothing
  const ContactModel undamped =
      make_contact_model(coefficients(0, 0, 0, 0.0, 0.2, 1.0), kNormk, kShearK, kY, kG);
  EXPECT_EQ(linear_exit_force(undamped, kKr, kKr, kM, 0.25 * 0.1 * kDt, 0.1, kDt), 0.0);
  EXPECT_EQ(linear_exit_force(m, kKr, kKr, kM, 0.25 * 0.1 * kDt, -0.1, kDt), 0.0);
  EXPECT_NEAR(linear_exit_force(m, kKr, kKr, kM, 1.0, 0.1, kDt), 0.5 * 0.3 * crit(kKn) * 0.1, 1e-18);
}

TEST(ContactModel, LinearAgainstARigidPartnerTakesItsOwnStiffness) {
  const ContactModel m = make_contact_model(coefficients(0, 0, 0, 0.0, 0.0, 1.0), kNormk, kShearK, kY, kG);
  History h;
  ContactInput in = input();
  in.kr_j = std::numeric_limits<double>::infinity();
  const ContactForces f = call<NormalLaw::Linear>(m, {}, h, in);
  EXPECT_NEAR(f.fn, kKr * kNormk * kD, 1e-16);  // Kn = k r NORMK = 50 N/m
}

TEST(ContactModel, LinearWithStickingTangentialSpring) {
  const ContactModel m = make_contact_model(coefficients(0.5, 0, 0, 0.3, 0.2, 1.0), kNormk, kShearK, kY, kG);
  History h;
  ContactOptions on;
  on.tangential = true;
  const ContactForces f = call<NormalLaw::Linear>(m, on, h);
  // xi = vt dt = (5e-8, 0, 0); Ft = -Kt xi - TDAMP 2 sqrt(m* Kt) vt, Kt = 2/7 Kn
  const double kt = kShearK * kKn;
  const Vec3 ft = -kt * (kDt * kVt) - 0.2 * crit(kt) * kVt;
  EXPECT_LT(norm(ft), 0.5 * f.fn);  // sticking
  expect_vec(h.shear, kDt * kVt, 1e-22);
  expect_vec(f.ft, ft, 1e-18);
  expect_vec(f.force, f.fn * kN + ft, 1e-16);
  EXPECT_NEAR(f.energy_t, 0.5 * kt * norm2(kDt * kVt), 1e-30);
}

TEST(ContactModel, LinearSlidingCapsTheSpringAtCoulomb) {
  // FRIC 0.01: mu |Fn| = 9.24e-6 N, below the spring-dashpot force.
  const ContactModel m = make_contact_model(coefficients(0.01, 0, 0, 0.3, 0.2, 1.0), kNormk, kShearK, kY, kG);
  History h;
  h.shear = {2e-6, 0, 0};  // a spring already stretched
  ContactOptions on;
  on.tangential = true;
  const ContactForces f = call<NormalLaw::Linear>(m, on, h);
  const double kt = kShearK * kKn;
  const double limit = 0.01 * f.fn;
  // The spring is scaled back to mu |Fn| / Kt, and no dashpot acts.
  expect_vec(h.shear, {limit / kt, 0, 0}, 1e-20);
  expect_vec(f.ft, {-limit, 0, 0}, 1e-18);
  EXPECT_NEAR(f.energy_t, 0.5 * limit * limit / kt, 1e-24);
}

TEST(ContactModel, LinearRollingSpringTakesTheTangentialSpin) {
  const ContactModel m =
      make_contact_model(coefficients(0.5, 0.1, 0, 0.3, 0.2, 1.0), kNormk, kShearK, kY, kG);
  History h;
  ContactOptions on;
  on.tangential = on.rolling = true;
  const ContactForces f = call<NormalLaw::Linear>(m, on, h);
  // kr = 2.25 Kn mu_r^2 R*^2; M = -kr dt w_t, w_t = (0, 3, 0) (the spin about n excluded)
  const double kr = 2.25 * kKn * 0.01 * kR * kR;
  expect_vec(f.m_roll, {0, -kr * kDt * 3.0, 0}, 1e-24);
  expect_vec(h.roll, f.m_roll, 0.0);           // the spring holds the torque
  EXPECT_LT(norm(f.m_roll), 0.1 * kR * f.fn);  // below its limit mu_r R* |Fn|
  EXPECT_EQ(f.m_twist, 0.0);
}

TEST(ContactModel, LinearTwistingSpringDashpotOnTheSpinAboutTheNormal) {
  const ContactModel m =
      make_contact_model(coefficients(0.5, 0.1, 0.2, 0.3, 0.2, 1.0), kNormk, kShearK, kY, kG);
  History h;
  ContactOptions on;
  on.tangential = on.rolling = on.twisting = true;
  const ContactForces f = call<NormalLaw::Linear>(m, on, h);
  // a = sqrt(R* d) = 1e-4; theta = W dt = 2e-6; kq = 0.5 Kt a^2, gq = 0.5 Dt a^2
  const double kt = kShearK * kKn, a = std::sqrt(kR * kD);
  const double theta = 2.0 * kDt;
  const double mq = -0.5 * kt * a * a * theta - 0.5 * 0.2 * crit(kt) * a * a * 2.0;
  EXPECT_LT(std::fabs(mq), 0.2 * a * f.fn);  // below FRICT a |Fn|
  EXPECT_NEAR(f.m_twist, mq, 1e-20);
  EXPECT_NEAR(h.twist, theta, 1e-20);
}

TEST(ContactModel, CapillaryBridgePullsAtContact) {
  ContactModel m = make_contact_model(coefficients(0, 0, 0, 0.0, 0.0, 1.0), kNormk, kShearK, kY, kG);
  m.gamma = 0.072;
  m.capvol = 0.01;
  m.capang = 20.0;
  History h;
  ContactOptions on;
  on.capillary = true;
  const ContactForces f = call<NormalLaw::Linear>(m, on, h);
  // r_bar = 2 r1 r2 / (r1 + r2) = 1e-3; F = 2 pi GAMMA r_bar cos(20 deg) toward j
  const double pull = 2.0 * std::numbers::pi * 0.072 * 1e-3 * std::cos(20.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(m.cohesion_at_contact(1e-3, 1e-3), pull, 1e-18);
  EXPECT_NEAR(f.fn, kKn * kD, 1e-16);  // fn is the spring's alone
  expect_vec(f.force, (kKn * kD - pull) * kN, 1e-16);
  // Apart, it decays as 1 / (1 + s / d_sp) and vanishes beyond rupture.
  const double v = 4.0 / 3.0 * std::numbers::pi * 2e-9 / 10.0 * 0.01;
  const double s = 1e-5, dsp = std::sqrt(s * s + 2.0 * v / (std::numbers::pi * 1e-3)) - s;
  EXPECT_NEAR(m.cohesion_apart(1e-3, 1e-3, s), -pull / (1.0 + s / dsp), 1e-15);
  EXPECT_EQ(m.cohesion_apart(1e-3, 1e-3, 1e-3), 0.0);
}

// Hertz: kn = 4/3 Y* sqrt(R* d), Sn = 2 Y* sqrt(R* d), kt = 8 G* sqrt(R* d),
// gn = -2 sqrt(5/6) beta sqrt(Sn m*), gt = -2 sqrt(5/6) beta sqrt(kt m*).
struct HertzRef {
  double kn, gn, kt, gt;
};
HertzRef hertz_ref(double beta, double sfp = 1.0) {
  const double a = std::sqrt(kR * kD);
  HertzRef h;
  h.kn = sfp * 4.0 / 3.0 * kY * a;
  h.kt = sfp * 8.0 * kG * a;
  h.gn = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sfp * 2.0 * kY * a * kM);
  h.gt = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(h.kt * kM);
  return h;
}

TEST(ContactModel, HertzNormalWithRestitutionDamping) {
  const ContactModel m = make_contact_model(coefficients(0, 0, 0, 0.9, 0.9, 0.5), kNormk, kShearK, kY, kG);
  History h;
  const ContactForces f = call<NormalLaw::Hertz>(m, {}, h);
  const HertzRef r = hertz_ref(law::hertz_beta(0.5));
  // NDAMP does not act with Hertz: COR does.
  EXPECT_NEAR(r.kn, 732.6007326007325, 1e-9);
  EXPECT_NEAR(f.fn, r.kn * kD - r.gn * kVn, 1e-15);      // the half-step velocity
  EXPECT_NEAR(f.energy_n, 0.4 * r.kn * kD * kD, 1e-22);  // 8/15 Y* sqrt(R*) d^(5/2)
  expect_vec(f.force, f.fn * kN, 1e-16);
}

TEST(ContactModel, HertzMindlinTangentialRollingAndTwisting) {
  const ContactModel m =
      make_contact_model(coefficients(0.5, 0.1, 0.2, 0.0, 0.0, 0.5), kNormk, kShearK, kY, kG);
  History h;
  ContactOptions on;
  on.tangential = on.rolling = on.twisting = true;
  const ContactForces f = call<NormalLaw::Hertz>(m, on, h);
  const HertzRef r = hertz_ref(law::hertz_beta(0.5));
  const Vec3 ft = -r.kt * (kDt * kVt) - r.gt * kVt;
  expect_vec(f.ft, ft, 1e-15);
  EXPECT_NEAR(f.energy_t, 0.5 * r.kt * norm2(kDt * kVt), 1e-28);
  const double kr = 2.25 * r.kn * 0.01 * kR * kR;
  expect_vec(f.m_roll, {0, -kr * kDt * 3.0, 0}, 1e-22);
  const double a = std::sqrt(kR * kD);
  EXPECT_NEAR(f.m_twist, -0.5 * r.kt * a * a * 2.0 * kDt - 0.5 * r.gt * a * a * 2.0, 1e-18);
  expect_vec(f.force, f.fn * kN + ft, 1e-15);
}

TEST(ContactModel, DampRatioIsAFractionOfCriticalOnTheTangentStiffness) {
  // A coupling's DAMP = 0.3 with Hertz: gn = 2 DAMP sqrt(Sn m*), gt = 2 DAMP sqrt(kt m*).
  PairCoefficients c = coefficients(0.5, 0, 0, 0.3, 0.3, 1.0);
  c.beta = damping_ratio_beta(0.3);
  const ContactModel m = make_contact_model(c, kNormk, kShearK, kY, kG);
  History h;
  ContactOptions on;
  on.tangential = true;
  const ContactForces f = call<NormalLaw::Hertz>(m, on, h);
  const double a = std::sqrt(kR * kD);
  const double sn = 2.0 * kY * a, kt = 8.0 * kG * a;
  EXPECT_NEAR(f.fn, 4.0 / 3.0 * kY * a * kD - 2.0 * 0.3 * std::sqrt(sn * kM) * kVn, 1e-15);
  expect_vec(f.ft, -kt * (kDt * kVt) - 2.0 * 0.3 * std::sqrt(kt * kM) * kVt, 1e-15);
}

TEST(ContactModel, SfpScalesTheSpringsAndKeepsTheDampingRatio) {
  PairCoefficients c = coefficients(0.5, 0, 0, 0.3, 0.3, 1.0);
  c.beta = law::hertz_beta(0.5);
  History h1, h2;
  ContactOptions on;
  on.tangential = true;
  const ContactForces hz =
      call<NormalLaw::Hertz>(make_contact_model(c, kNormk, kShearK, kY, kG, 4.0), on, h1);
  const HertzRef r = hertz_ref(c.beta, 4.0);
  EXPECT_NEAR(hz.fn, r.kn * kD - r.gn * kVn, 1e-14);
  expect_vec(hz.ft, -r.kt * (kDt * kVt) - r.gt * kVt, 1e-14);
  // Linear: Kn x 4, Dn x 2 (sqrt(4)), so the fraction of critical stays 0.3.
  const ContactForces ln =
      call<NormalLaw::Linear>(make_contact_model(c, kNormk, kShearK, kY, kG, 4.0), {}, h2);
  EXPECT_NEAR(ln.fn, 4.0 * kKn * kD - 0.3 * crit(4.0 * kKn) * vn_end(4.0 * kKn), 1e-16);
}

TEST(ContactModel, ZeroCoefficientsGiveZeroTorquesWhenTheSubModelsRun) {
  // A pair without friction in a run where other pairs have it: the
  // sub-models run and give nothing.
  const ContactModel m = make_contact_model(coefficients(0, 0, 0, 0.3, 0.2, 1.0), kNormk, kShearK, kY, kG);
  History h;
  ContactOptions on;
  on.tangential = on.rolling = on.twisting = true;
  const ContactForces f = call<NormalLaw::Linear>(m, on, h);
  expect_vec(f.ft, {}, 0.0);
  expect_vec(f.m_roll, {}, 0.0);
  EXPECT_EQ(f.m_twist, 0.0);
  expect_vec(f.force, f.fn * kN, 0.0);
}

}  // namespace
}  // namespace demfem
