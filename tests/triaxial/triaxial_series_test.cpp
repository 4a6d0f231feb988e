// The triaxial series (examples/triaxial), step by step under ctest
// (tests/triaxial/CMakeLists.txt chains them): Steps.* write the decks,
// prepare the specimens and run the tests; Checks.* read the runs' outputs
// and hold them to the validation:
//   MohrCoulomb        peak friction angles sin(phi) = q / (q + 2 sigma3) at
//                      50, 100 and 200 kPa within 1.5 degrees of each other,
//                      and the least-squares envelope's cohesion within 5 %
//                      of the smallest sigma3 (the spheres are cohesionless);
//   RateIndependence   the inertial number I = (d eps/dt) d sqrt(rho / p)
//                      below 1e-3 through every shear;
//   DenseDilatesLooseContracts  the dense specimen peaks and dilates, the
//                      loose one (grown with friction) contracts;
//   CriticalState      both end (18-20 % strain) at stress ratios q/p within
//                      10 % of each other;
//   MembraneCorrection a membrane ten times stiffer raises the deviator the
//                      laboratory measures (the platen's whole load, the
//                      membrane tied to it included, less the cell pressure)
//                      by ASTM D4767's 4 E_m t_m eps_a / D for the added
//                      modulus within 20 %;
//   ExampleWritesItsPlots  plots.py builds the curves and writes its PNGs.
// The environment: DEMFEM_TRIAXIAL_VARIANT (small, full),
// DEMFEM_TRIAXIAL_DIR (the working folder), DEMFEM_TRIAXIAL_DECK and
// DEMFEM_TRIAXIAL_STRAIN (a run's deck and its final axial strain),
// DEMFEM_PYTHON (Debian's python3, with matplotlib).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "demfem/io/deck.hpp"
#include "demfem/io/run_case.hpp"
#include "support/io_support.hpp"

namespace demfem::triaxial {
namespace {

namespace fs = std::filesystem;
using test::slurp;
using test::split;

const std::string kExample = std::string(DEMFEM_SOURCE_DIR) + "/examples/triaxial/";

// The variants as make_decks.py writes them.
struct Variant {
  std::string name;
  double diameter;       // m; height twice that
  int sides;             // of the membrane's polygon
  double consolidation;  // s: stage 1
  double strain_rate;    // 1/s: stage 2
  double grain_d;        // mean grain diameter
  double section() const { return sides * std::pow(diameter / 2, 2) * std::tan(M_PI / sides); }
  double height() const { return 2 * diameter; }
};
constexpr double kGrainRho = 2650.0 * 100;  // the decks' density scaling
constexpr double kMembraneE = 1.4e6, kMembraneT = 0.2e-3;
constexpr int kTopPlaten = 11;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

Variant variant() {
  const std::string v = env("DEMFEM_TRIAXIAL_VARIANT");
  if (v == "full") return {"full", 36e-3, 112, 0.25, 0.2, 2.0e-3};
  return {"small", 8e-3, 50, 0.2, 0.25, 0.9e-3};
}

fs::path work_dir() { return env("DEMFEM_TRIAXIAL_DIR"); }

std::vector<std::vector<double>> csv_rows(const fs::path& csv) { return test::csv_rows(slurp(csv)); }

// One point of a test's curve, compression positive (as triaxial.py).
struct Point {
  double time, axial_strain, volumetric_strain, sigma_axial, sigma_radial, load_cell;
  double deviator() const { return sigma_axial - sigma_radial; }
  double mean_stress() const { return (sigma_axial + 2 * sigma_radial) / 3; }
};

// The curve of the run in dir/NAME.out from the end of consolidation on:
// strains from there; the section by the laboratory's area correction
// A0 (1 - eps_v) / (1 - eps_a) (the membrane sinks into the outer pores as
// the pressure comes on, so its volume measures changes, not the size);
// sigma_axial the spheres' force on the top platen over it, load_cell the
// platen's whole load (rbforc.csv: the membrane tied to it included);
// sigma_radial region 2's Love-Weber sum (every sphere) over the volume.
std::vector<Point> curve(const std::string& run) {
  const Variant v = variant();
  const fs::path out = work_dir() / (run + ".out");
  auto by_time = [](const std::vector<std::vector<double>>& rs, int id) {
    std::map<double, std::vector<double>> m;
    for (const auto& r : rs)
      if (id < 0 || static_cast<int>(r[1]) == id) m[r[0]] = r;
    return m;
  };
  const auto rb = by_time(csv_rows(out / "rbdout.csv"), kTopPlaten);  // time,pid,x,y,z,vx,vy,vz,...
  const auto rf = by_time(csv_rows(out / "rbforc.csv"), kTopPlaten);  // time,pid,fx,fy,fz,...
  const auto rc = by_time(csv_rows(out / "rcforc.csv"), kTopPlaten);  // time,surface,fx,fy,fz
  const auto vol = by_time(csv_rows(out / "volume_1.csv"), -1);       // time,volume,inner_volume,area
  const auto whole = by_time(csv_rows(out / "measure_2.csv"), -1);    // time,spheres,phi,Z,Zm,sxx,syy,...
  const double v_region = M_PI * std::pow(0.75 * v.diameter, 2) * 1.5 * v.height();  // make_decks.py
  std::vector<Point> c;
  double z0 = 0.0, v0 = 0.0, h0 = 0.0;
  for (const auto& [t, b] : rb) {
    if (t < v.consolidation - 1e-9 || !rc.count(t) || !rf.count(t) || !vol.count(t) || !whole.count(t))
      continue;
    const double z = b[4], vi = vol.at(t)[2];
    if (c.empty()) {
      z0 = z;
      v0 = vi;
      h0 = z - 0.5e-3;  // the platen's contact face: half its 1 mm thickness below its centre
    }
    const double ea = (z0 - z) / h0, ev = (v0 - vi) / v0;
    const double area = v.section() * (1 - ev) / (1 - ea);
    const double h = h0 - (z0 - z);
    const auto& w = whole.at(t);
    c.push_back(
        {t, ea, ev, rc.at(t)[4] / area, -0.5 * (w[5] + w[6]) * v_region / (area * h), rf.at(t)[4] / area});
  }
  return c;
}

const Point& peak(const std::vector<Point>& c) {
  return *std::max_element(c.begin(), c.end(),
                           [](const Point& a, const Point& b) { return a.deviator() < b.deviator(); });
}

template <class F>
double mean_over(const std::vector<Point>& c, double e0, double e1, F f) {
  double s = 0.0;
  int n = 0;
  for (const Point& p : c)
    if (p.axial_strain >= e0 && p.axial_strain <= e1) {
      s += f(p);
      ++n;
    }
  return n ? s / n : std::nan("");
}

double degrees(double rad) { return rad * 180.0 / M_PI; }

// ---- the steps ----------------------------------------------------------

TEST(Steps, Decks) {
  fs::create_directories(work_dir());
  const std::string cmd =
      env("DEMFEM_PYTHON") + " " + kExample + "make_decks.py --out " + work_dir().string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// A deck of the working folder run to its end (a preparation), or to the
// axial strain DEMFEM_TRIAXIAL_STRAIN (a test).
void run_deck() {
  const Variant v = variant();
  const std::string deck = env("DEMFEM_TRIAXIAL_DECK");
  world::WorldModel m = io::read_deck((work_dir() / deck).string());
  const std::string strain = env("DEMFEM_TRIAXIAL_STRAIN");
  if (!strain.empty()) m.time.end_time = v.consolidation + std::stod(strain) / v.strain_rate;
  io::RunOptions opt;
  opt.out_dir = (work_dir() / (deck.substr(0, deck.size() - 2) + ".out")).string();
  const io::Summary s = io::run_case(std::move(m), opt);
  ASSERT_EQ(s.status, "ok") << deck << ": " << s.message;
}

TEST(Steps, Prepare) { run_deck(); }
TEST(Steps, Run) { run_deck(); }

// ---- the checks ---------------------------------------------------------

TEST(Checks, MohrCoulomb) {
  const Variant v = variant();
  std::vector<double> s3, s1, phi;
  for (int kpa : {50, 100, 200}) {
    const auto c = curve("tri_" + v.name + "_" + std::to_string(kpa));
    ASSERT_GT(c.size(), 20u);
    const double sigma3 = kpa * 1e3, q = peak(c).deviator();
    s3.push_back(sigma3);
    s1.push_back(sigma3 + q);
    phi.push_back(degrees(std::asin(q / (q + 2 * sigma3))));
    std::printf("sigma3 %3d kPa: peak q %.1f kPa at eps_a %.2f %%, phi %.2f deg\n", kpa, q / 1e3,
                100 * peak(c).axial_strain, phi.back());
  }
  const double spread = *std::max_element(phi.begin(), phi.end()) - *std::min_element(phi.begin(), phi.end());
  EXPECT_LE(spread, 1.5);
  // sigma1 = Kp sigma3 + b by least squares; c = b / (2 sqrt(Kp)).
  const double mx = (s3[0] + s3[1] + s3[2]) / 3, my = (s1[0] + s1[1] + s1[2]) / 3;
  double sxy = 0.0, sxx = 0.0;
  for (int k = 0; k < 3; ++k) {
    sxy += (s3[k] - mx) * (s1[k] - my);
    sxx += (s3[k] - mx) * (s3[k] - mx);
  }
  const double kp = sxy / sxx, b = my - kp * mx;
  const double cohesion = b / (2 * std::sqrt(kp));
  std::printf("envelope: phi %.2f deg, c %.2f kPa; spread of the peak angles %.2f deg\n",
              degrees(std::asin((kp - 1) / (kp + 1))), cohesion / 1e3, spread);
  EXPECT_LE(std::abs(cohesion), 0.05 * s3[0]);
}

TEST(Checks, RateIndependence) {
  const Variant v = variant();
  for (int kpa : {50, 100, 200}) {
    const auto c = curve("tri_" + v.name + "_" + std::to_string(kpa));
    ASSERT_GT(c.size(), 20u);
    double worst = 0.0;
    for (size_t k = 1; k < c.size(); ++k) {
      const double rate = (c[k].axial_strain - c[k - 1].axial_strain) / (c[k].time - c[k - 1].time);
      worst = std::max(worst, std::abs(rate) * v.grain_d * std::sqrt(kGrainRho / c[k].mean_stress()));
    }
    std::printf("sigma3 %3d kPa: largest inertial number %.2e\n", kpa, worst);
    EXPECT_LT(worst, 1e-3) << kpa << " kPa";
  }
}

struct DenseAndLoose {
  std::vector<Point> dense, loose;
  DenseAndLoose() {
    const Variant v = variant();
    dense = curve("tri_" + v.name + "_100");
    loose = curve("tri_" + v.name + "_loose_100");
  }
  bool complete() const {
    return dense.size() > 20 && loose.size() > 20 && dense.back().axial_strain > 0.195 &&
           loose.back().axial_strain > 0.195;
  }
};

double stress_ratio(const Point& p) { return p.deviator() / p.mean_stress(); }
double deviator(const Point& p) { return p.deviator(); }

TEST(Checks, DenseDilatesLooseContracts) {
  const DenseAndLoose s;
  ASSERT_TRUE(s.complete());
  const double q_end_dense = mean_over(s.dense, 0.18, 0.2, deviator);
  std::printf("dense: peak q %.1f kPa at %.2f %%, q at 18-20 %% %.1f kPa, eps_v at the end %+.2f %%\n",
              peak(s.dense).deviator() / 1e3, 100 * peak(s.dense).axial_strain, q_end_dense / 1e3,
              100 * s.dense.back().volumetric_strain);
  std::printf("loose: peak q %.1f kPa at %.2f %%, eps_v at the end %+.2f %%\n",
              peak(s.loose).deviator() / 1e3, 100 * peak(s.loose).axial_strain,
              100 * s.loose.back().volumetric_strain);
  EXPECT_GT(peak(s.dense).deviator(), 1.15 * q_end_dense);  // a peak, then softening
  EXPECT_LT(s.dense.back().volumetric_strain, 0.0);         // dilation (compression positive)
  EXPECT_GT(s.loose.back().volumetric_strain, 0.0);         // contraction
  EXPECT_GT(peak(s.dense).deviator(), 1.3 * peak(s.loose).deviator());
}

TEST(Checks, CriticalState) {
  const DenseAndLoose s;
  ASSERT_TRUE(s.complete());
  const double m_dense = mean_over(s.dense, 0.18, 0.2, stress_ratio);
  const double m_loose = mean_over(s.loose, 0.18, 0.2, stress_ratio);
  std::printf("q/p at 18-20 %%: dense %.3f, loose %.3f\n", m_dense, m_loose);
  EXPECT_NEAR(m_loose / m_dense, 1.0, 0.10);
}

TEST(Checks, MembraneCorrection) {
  const Variant v = variant();
  const auto soft = curve("tri_" + v.name + "_100");
  const auto stiff = curve("tri_" + v.name + "_100_stiff");
  ASSERT_GT(stiff.size(), 20u);
  // The deviator the laboratory measures (the load cell less the cell
  // pressure), averaged over 5-10 % axial strain; ASTM D4767's correction
  // for the added modulus (9 E_m) over the same points.
  constexpr double kCell = 100e3;
  auto lab_q = [](const Point& p) { return p.load_cell - kCell; };
  const double rise = mean_over(stiff, 0.05, 0.1, lab_q) - mean_over(soft, 0.05, 0.1, lab_q);
  const double astm = 9 * mean_over(soft, 0.05, 0.1, [&](const Point& p) {
                        return 4 * kMembraneE * kMembraneT * p.axial_strain / v.diameter;
                      });
  std::printf("deviator rise with the membrane 10x stiffer %.2f kPa; ASTM D4767 9 x 4 E t eps / D %.2f kPa\n",
              rise / 1e3, astm / 1e3);
  EXPECT_NEAR(rise / astm, 1.0, 0.2);
}

TEST(Checks, ExampleWritesItsPlots) {
  const Variant v = variant();
  const std::string cmd =
      env("DEMFEM_PYTHON") + " " + kExample + "plots.py " + v.name + " --dir " + work_dir().string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const std::string png : {"triaxial_", "mohr_"}) {
    const fs::path p = work_dir() / (png + v.name + ".png");
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 20000u) << p;  // an empty figure is smaller
    EXPECT_EQ(slurp(p).substr(1, 3), "PNG") << p;
  }
  const auto series = csv_rows(work_dir() / ("series_" + v.name + ".csv"));
  EXPECT_EQ(series.size(), 3u);
  for (const std::string csv : {"50", "100", "200"})
    EXPECT_TRUE(fs::exists(work_dir() / ("tri_" + v.name + "_" + csv + ".out") / "triaxial.csv"));
}

}  // namespace
}  // namespace demfem::triaxial
