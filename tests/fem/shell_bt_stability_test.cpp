// Checks fem/src/shell_bt.cpp (Belytschko-Tsay shells) for what keeps a run
// stable: the lumped mass, the time step and rotary inertia, triangles, the
// input checks and the hourglass control, against closed-form values.
#include "demfem/fem/shell_bt.hpp"
#include "fem/shell_support.hpp"

namespace demfem::fem {
namespace {

TEST(ShellMass, LumpedMassAndTimeStep) {
  // A general quad and a triangle: the masses sum to rho t A, equal shares;
  // the step is A / longest side (quad), 2 A / longest side (triangle) over
  // the plate wave speed.
  const std::vector<Vec3> x = {{0.0, 0.0, 0.0},  {2.0, 0.2, 0.0}, {1.7, 1.4, 0.3},
                               {-0.2, 1.0, 0.1}, {3.0, 0.0, 0.0}, {4.0, 2.0, 0.0}};
  const double c = std::sqrt(kE / (kRho * (1 - kNu * kNu)));
  {
    ShellBlock b(block({{0, 1, 2, 3}}), elastic(), section(), hourglass(), x.data());
    std::vector<double> mass(x.size(), 0.0), inertia(x.size(), 0.0);
    b.lump_mass(mass.data(), inertia.data());
    const double area = 0.5 * norm(cross(x[2] - x[0], x[3] - x[1]));
    double total = 0.0;
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(mass[i], kRho * kT * area / 4, 1e-14 * kRho * kT * area) << i;
      EXPECT_GE(inertia[i], mass[i] * kT * kT / 12) << i;
      total += mass[i];
    }
    EXPECT_NEAR(total, kRho * kT * area, 1e-14 * kRho * kT * area);
    const double side =
        std::max({norm(x[1] - x[0]), norm(x[2] - x[1]), norm(x[3] - x[2]), norm(x[0] - x[3])});
    EXPECT_NEAR(b.stable_time_step(x.data()), area / side / c, 1e-14 * area / side / c);
  }
  {
    ShellBlock b(block({{1, 4, 5, 5}}), elastic(), section(), hourglass(), x.data());
    std::vector<double> mass(x.size(), 0.0), inertia(x.size(), 0.0);
    b.lump_mass(mass.data(), inertia.data());
    const double area = 0.5 * norm(cross(x[4] - x[1], x[5] - x[1]));
    EXPECT_NEAR(mass[1] + mass[4] + mass[5], kRho * kT * area, 1e-14 * kRho * kT * area);
    for (int i : {1, 4, 5}) EXPECT_NEAR(mass[i], kRho * kT * area / 3, 1e-14 * kRho * kT * area);
    for (int i : {0, 2, 3}) EXPECT_EQ(mass[i], 0.0);
    const double side = std::max({norm(x[4] - x[1]), norm(x[5] - x[4]), norm(x[1] - x[5])});
    EXPECT_NEAR(b.stable_time_step(x.data()), 2 * area / side / c, 1e-14 * area / side / c);
  }
}

// Eigenvalues of a symmetric matrix (cyclic Jacobi).
std::vector<double> eigenvalues(std::vector<std::vector<double>> a) {
  const size_t n = a.size();
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.0, diag = 0.0;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) (i == j ? diag : off) += a[i][j] * a[i][j];
    if (off <= 1e-30 * diag) break;
    for (size_t p = 0; p < n; ++p)
      for (size_t q = p + 1; q < n; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = 0.5 * (a[q][q] - a[p][p]) / a[p][q];
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (size_t k = 0; k < n; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (size_t k = 0; k < n; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  std::vector<double> ev(n);
  for (size_t i = 0; i < n; ++i) ev[i] = a[i][i];
  return ev;
}

// The stiffness matrix of one element at rest (6 dofs per distinct node:
// vx, vy, vz, wx, wy, wz) by columns: one step of dt = 1 at x0 with one unit
// rate gives minus a column (the kernel is linear in the rates at fixed x).
std::vector<std::vector<double>> stiffness(const std::vector<Vec3>& x0, const std::array<int32_t, 4>& nd,
                                           const Material& mat, double t, HourglassControl hg) {
  const size_t nn = x0.size(), n = 6 * nn;
  std::vector<std::vector<double>> k(n, std::vector<double>(n, 0.0));
  for (size_t j = 0; j < n; ++j) {
    Nodes s(x0);
    ShellBlock b(block({nd}, t), mat, section(2), hg, x0.data());
    (j % 6 < 3 ? s.v : s.w)[j / 6][static_cast<int>(j % 6 % 3)] = 1.0;
    ForceTotals totals;
    forces(b, s, 1.0, totals);
    for (size_t i = 0; i < n; ++i) k[i][j] = -(i % 6 < 3 ? s.f : s.m)[i / 6][static_cast<int>(i % 6 % 3)];
  }
  return k;
}

struct Case {
  const char* name;
  std::vector<Vec3> x;
  std::array<int32_t, 4> nd;
  double t, nu;
};

TEST(ShellMass, RotationalInertiaDoesNotLowerTheStableStep) {
  // The largest frequency of the element with its lumped masses and rotary
  // inertias, from the eigenvalues of M^-1/2 K M^-1/2, is that of its
  // membrane (in-plane) dofs or at most 2 c / L (the frequency of the
  // stable_time_step() estimate): the rotations, the transverse shear and
  // the bending do not set the step. Also: K is symmetric (1e-12).
  const double s3 = std::sqrt(3.0);
  const std::vector<Case> cases = {
      {"square nu 0.3", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 3}, 0.01, 0.3},
      {"square nu 0", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 3}, 0.01, 0.0},
      {"square nu 0.49", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 3}, 0.01, 0.49},
      {"thick square", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 3}, 0.6, 0.3},
      {"rectangle 4:1", {{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {0, 1, 0}}, {0, 1, 2, 3}, 0.02, 0.3},
      {"distorted quad",
       {{0.1, 0, 0}, {1.2, 0.1, 0}, {1.0, 0.9, 0}, {-0.1, 1.1, 0}},
       {0, 1, 2, 3},
       0.01,
       0.3},
      {"equilateral triangle nu 0", {{0, 0, 0}, {1, 0, 0}, {0.5, 0.5 * s3, 0}}, {0, 1, 2, 2}, 0.01, 0.0},
      {"right triangle", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 2}, 0.01, 0.3},
  };
  for (const Case& cs : cases) {
    const Material mat = elastic(kE, cs.nu);
    const auto k = stiffness(cs.x, cs.nd, mat, cs.t, hourglass(4, 0.1));
    const size_t n = k.size();
    double kmax = 0.0;
    for (size_t i = 0; i < n; ++i) kmax = std::max(kmax, std::abs(k[i][i]));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < i; ++j)
        EXPECT_NEAR(k[i][j], k[j][i], 1e-12 * kmax) << cs.name << " " << i << "," << j;
    ShellBlock b(block({cs.nd}, cs.t), mat, section(2), hourglass(4, 0.1), cs.x.data());
    std::vector<double> mass(cs.x.size(), 0.0), inertia(cs.x.size(), 0.0);
    b.lump_mass(mass.data(), inertia.data());
    std::vector<double> sq(n);
    for (size_t i = 0; i < n; ++i) sq[i] = 1.0 / std::sqrt(i % 6 < 3 ? mass[i / 6] : inertia[i / 6]);
    auto scaled = k;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) scaled[i][j] = 0.5 * (k[i][j] + k[j][i]) * sq[i] * sq[j];
    // In-plane dofs alone (vx, vy of the flat element in z = 0).
    std::vector<size_t> in_plane;
    for (size_t i = 0; i < n; ++i)
      if (i % 6 < 2) in_plane.push_back(i);
    std::vector<std::vector<double>> sub(in_plane.size(), std::vector<double>(in_plane.size()));
    for (size_t i = 0; i < in_plane.size(); ++i)
      for (size_t j = 0; j < in_plane.size(); ++j) sub[i][j] = scaled[in_plane[i]][in_plane[j]];
    const auto all = eigenvalues(scaled), membrane = eigenvalues(sub);
    const double lam_all = *std::max_element(all.begin(), all.end());
    const double lam_mem = *std::max_element(membrane.begin(), membrane.end());
    const double dt = b.stable_time_step(cs.x.data());
    const double bound = std::max(lam_mem, 4.0 / (dt * dt));
    EXPECT_LE(lam_all, bound * (1.0 + 1e-9))
        << cs.name << ": omega dt = " << std::sqrt(lam_all) * dt << ", membrane " << std::sqrt(lam_mem) * dt;
    // The scaling is not gratuitous: I / m stays below the element area.
    const double area = 0.5 * norm(cross(cs.x[cs.nd[2]] - cs.x[cs.nd[0]], cs.x[cs.nd[3]] - cs.x[cs.nd[1]]));
    for (size_t i = 0; i < cs.x.size(); ++i) {
      EXPECT_LE(inertia[i] / mass[i], area) << cs.name;
      std::printf("%-28s omega_max dt %.4f (membrane %.4f), I / (m A) %.4f\n", cs.name,
                  std::sqrt(lam_all) * dt, std::sqrt(lam_mem) * dt, inertia[i] / mass[i] / area);
      break;
    }
  }
}

TEST(ShellMass, FreeMeshIsStableAtTheStableStep) {
  // A free 4 x 4 mesh (distorted, two of its cells cut into triangles) with
  // random nodal velocities and angular velocities, integrated by central
  // differences with the lumped masses and rotary inertias at 0.9 x
  // stable_time_step() (LS-DYNA's TSSFAC) for 20000 steps: the kinetic
  // energy never exceeds the initial one by more than 10 % (an instability
  // grows without bound). And the energy balance: central differences with
  // the trapezoid of the power keep kinetic + internal work - dt^2 sum
  // |f|^2 / (8 m) equal to the initial energy, to round-off (1e-9) when the
  // reported power is that of the forces added.
  for (int ihq : {4, 1}) {
    std::vector<Vec3> x0;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i) {
        const bool edge = i == 0 || j == 0 || i == 4 || j == 4;
        x0.push_back({0.25 * i + (edge ? 0.0 : 0.05 * u(rng)), 0.25 * j + (edge ? 0.0 : 0.05 * u(rng)), 0.0});
      }
    std::vector<std::array<int32_t, 4>> cells;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const int32_t a = j * 5 + i, b = a + 1, c = a + 6, d = a + 5;
        if ((i == 1 && j == 2) || (i == 3 && j == 0)) {
          cells.push_back({a, b, c, c});
          cells.push_back({a, c, d, d});
        } else {
          cells.push_back({a, b, c, d});
        }
      }
    Nodes n(x0);
    ShellBlock b(block(cells, 0.01), elastic(), section(2), hourglass(ihq, 0.1), n.x0.data());
    std::vector<double> mass(n.size(), 0.0), inertia(n.size(), 0.0);
    b.lump_mass(mass.data(), inertia.data());
    for (size_t i = 0; i < n.size(); ++i) {
      n.v[i] = {u(rng), u(rng), u(rng)};
      n.w[i] = {10.0 * u(rng), 10.0 * u(rng), 0.0};
    }
    const double dt = 0.9 * b.stable_time_step(n.x0.data());
    // Kinetic energy at t + dt from the velocities of t + dt/2 and the
    // forces of t + dt, and the dt^2 |f|^2 / 8 m term.
    double shadow = 0.0;
    auto kinetic = [&]() {
      double e = 0.0;
      shadow = 0.0;
      for (size_t i = 0; i < n.size(); ++i) {
        e += 0.5 * mass[i] * norm2(n.v[i] + (0.5 * dt / mass[i]) * n.f[i]) +
             0.5 * inertia[i] * norm2(n.w[i] + (0.5 * dt / inertia[i]) * n.m[i]);
        shadow += dt * dt / 8.0 * (norm2(n.f[i]) / mass[i] + norm2(n.m[i]) / inertia[i]);
      }
      return e;
    };
    // At rest in the undeformed shape at t = 0 (no force): v(dt/2) = v0.
    const double e0 = kinetic();
    double work = 0.0, kmax = 0.0, kin = e0;
    for (int step = 0; step < 20000; ++step) {
      double p_before = 0.0;  // forces of t with the velocities of t + dt/2
      for (size_t i = 0; i < n.size(); ++i) {
        if (step > 0) {
          n.v[i] += (dt / mass[i]) * n.f[i];
          n.w[i] += (dt / inertia[i]) * n.m[i];
        }
        p_before += dot(n.f[i], n.v[i]) + dot(n.m[i], n.w[i]);
        n.x[i] += dt * n.v[i];
      }
      ForceTotals totals;
      ASSERT_TRUE(forces(b, n, dt, totals)) << "step " << step;
      work -= 0.5 * dt * (p_before + totals.internal_power);
      kin = kinetic();
      kmax = std::max(kmax, kin);
    }
    EXPECT_LE(kmax, 1.1 * e0) << "IHQ " << ihq;
    const double balance = kin - shadow + work - e0;
    EXPECT_LE(std::abs(balance), 1e-9 * e0) << "IHQ " << ihq;
    std::printf("IHQ %d: kinetic max / initial %.4f, at the end %.4f; internal work / initial %.4f\n", ihq,
                kmax / e0, kin / e0, work / e0);
  }
}

TEST(ShellTriangle, MembranePatchIsExactAndFinite) {
  // The degenerate quad is the constant strain triangle: exact for constant
  // strain (same checks as the quad patch), no NaN, no hourglass.
  membrane_patch(kPatchTriangles, Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
  membrane_patch(kPatchTriangles, rotation({0.3, 1.0, -2.0}, 2.0));
}

TEST(ShellTriangle, RandomMotionGivesFiniteForcesAndNoHourglass) {
  Nodes n({{0.0, 0.0, 0.0}, {1.0, 0.1, 0.0}, {0.3, 0.8, 0.1}});
  ShellBlock b(block({{0, 1, 2, 2}}), elastic(), section(5), hourglass(4, 0.1), n.x0.data());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int s = 0; s < 20; ++s) {
    for (size_t i = 0; i < 3; ++i) {
      n.v[i] = {u(rng), u(rng), u(rng)};
      n.w[i] = {u(rng), u(rng), u(rng)};
      n.x[i] += 1e-4 * n.v[i];
    }
    ForceTotals totals;
    ASSERT_TRUE(forces(b, n, 1e-4, totals));
    EXPECT_EQ(totals.hourglass_power, 0.0);
    Vec3 fsum;
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_TRUE(finite(n.f[i]) && finite(n.m[i]));
      fsum += n.f[i];
    }
    // Equilibrium of the element's forces (1e-12 of the largest).
    double fmax = 0.0;
    for (size_t i = 0; i < 3; ++i) fmax = std::max(fmax, norm(n.f[i]));
    EXPECT_LE(norm(fsum), 1e-12 * fmax);
    // The power counts the shared node once: sum over the distinct nodes.
    double p = 0.0;
    for (size_t i = 0; i < 3; ++i) p += dot(n.f[i], n.v[i]) + dot(n.m[i], n.w[i]);
    EXPECT_NEAR(totals.internal_power, p, 1e-10 * std::abs(p));
  }
}

TEST(ShellInput, BadInputThrowsNamingTheElement) {
  const std::vector<Vec3> x = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
  auto throws = [&](const std::vector<std::array<int32_t, 4>>& nodes, double t, const Material& mat,
                    ShellSectionParams sec, HourglassControl hg, const std::string& id,
                    const std::string& what) {
    try {
      ShellBlock b(block(nodes, t, 11), mat, sec, hg, x.data());
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::InvalidInput);
      EXPECT_NE(std::string(e.what()).find("element " + id), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const auto quad = std::vector<std::array<int32_t, 4>>{{0, 1, 2, 3}};
  throws({{0, 1, 2, 3}, {1, 4, 2, 2}}, 0.0, elastic(), section(), hourglass(), "11", "zero thickness");
  throws(quad, -0.1, elastic(), section(), hourglass(), "11", "thickness");
  // Element 12 is collinear (0, 1, 4 on the x axis).
  throws({{0, 1, 2, 3}, {0, 1, 4, 4}}, kT, elastic(), section(), hourglass(), "12", "zero area");
  throws(quad, kT, elastic(), section(0), hourglass(), "11", "NIP = 0");
  throws(quad, kT, elastic(), section(11), hourglass(), "11", "NIP = 11");
  Material rigid = elastic();
  rigid.kind = MaterialKind::Rigid;
  throws(quad, kT, rigid, section(), hourglass(), "11", "take *MAT_ELASTIC");
  Material visco = elastic();
  visco.kind = MaterialKind::Viscoelastic;
  throws(quad, kT, visco, section(), hourglass(), "11", "take *MAT_ELASTIC");
  throws(quad, kT, elastic(0.0), section(), hourglass(), "11", "Young's modulus");
  throws(quad, kT, elastic(kE, 0.5), section(), hourglass(), "11", "Poisson");
  throws(quad, kT, elastic(kE, -1.0), section(), hourglass(), "11", "Poisson");
  Material light = elastic();
  light.density = 0.0;
  throws(quad, kT, light, section(), hourglass(), "11", "density");
  throws({{0, 1, 2, -1}}, kT, elastic(), section(), hourglass(), "11", "negative node index");
  throws({{0, 1, 1, 3}}, kT, elastic(), section(), hourglass(), "11", "a node repeats");
  throws(quad, kT, elastic(), section(), hourglass(7, 0.1), "11", "IHQ = 7");
}

TEST(ShellInput, InsideOutElementFailsNamingIt) {
  Nodes n({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  ShellBlock b(block({{0, 1, 2, 3}}, kT, 12), elastic(), section(), hourglass(), n.x0.data());
  ForceTotals totals;
  ASSERT_TRUE(forces(b, n, 1e-3, totals));
  n.x[2] = {-1.0, -1.0, 0.0};  // node 3 pushed through: the normal reverses
  ElementFailure failure;
  EXPECT_FALSE(
      b.add_forces(n.x.data(), n.v.data(), n.w.data(), 1e-3, n.f.data(), n.m.data(), totals, failure));
  EXPECT_EQ(failure.element, 12);
  EXPECT_NE(failure.message.find("element 12 turned inside out"), std::string::npos) << failure.message;
  // Collapsed onto a line: no normal at all.
  n.x = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  ElementFailure f2;
  EXPECT_FALSE(b.add_forces(n.x.data(), n.v.data(), n.w.data(), 1e-3, n.f.data(), n.m.data(), totals, f2));
  EXPECT_EQ(f2.element, 12);
  // A non-finite velocity: a failure, not a NaN force.
  n.x = n.x0;
  n.v[1].x = std::nan("");
  ElementFailure f3;
  EXPECT_FALSE(b.add_forces(n.x.data(), n.v.data(), n.w.data(), 1e-3, n.f.data(), n.m.data(), totals, f3));
  EXPECT_NE(f3.message.find("element 12"), std::string::npos) << f3.message;
}

// A unit square (side a) given the hourglass pattern h = (+, -, +, -) of
// size delta in one kind of dof over one step: vz (transverse), wx
// (bending) or vx (membrane). The only forces are the hourglass ones, since
// h is orthogonal to every linear field (here gamma = h, b . h = 0).
struct HourglassCase {
  Nodes n{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
  ShellBlock b;
  HourglassCase(int ihq, double qm)
      : b(block({{0, 1, 2, 3}}), elastic(), section(2), hourglass(ihq, qm), n.x0.data()) {}
};

TEST(ShellHourglass, TransverseStiffnessFormRestoresAndPersists) {
  const double h[4] = {1, -1, 1, -1}, delta = 1e-5, dt = 1e-4, qm = 0.1;
  HourglassCase c(4, qm);
  for (size_t i = 0; i < 4; ++i) {
    c.n.v[i] = {0.0, 0.0, h[i] * delta / dt};
    c.n.x[i] = c.n.x0[i] + dt * c.n.v[i];
  }
  ForceTotals totals;
  ASSERT_TRUE(forces(c.b, c.n, dt, totals));
  // f_z = -gamma_I QM SHRF G t^3 BB / 12 (gamma . u), BB = 2 / A = 2, gamma . u = 4 delta.
  const double g = kE / (2 * (1 + kNu)), kw = qm * (5.0 / 6) * g * kT * kT * kT * 2.0 / 12.0;
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(c.n.f[i].z, -h[i] * kw * 4 * delta, 1e-12 * kw * 4 * delta) << i;
    EXPECT_NEAR(std::hypot(c.n.f[i].x, c.n.f[i].y), 0.0, 1e-12 * kw * 4 * delta) << i;
    EXPECT_LE(norm(c.n.m[i]), 1e-12 * kw * 4 * delta) << i;
  }
  // Hourglass power = power of all forces = -kw (4 delta)^2 / dt < 0.
  EXPECT_NEAR(totals.hourglass_power, -kw * 16 * delta * delta / dt, 1e-10 * kw * 16 * delta * delta / dt);
  EXPECT_NEAR(totals.internal_power, totals.hourglass_power, 1e-10 * std::abs(totals.hourglass_power));
  // Held still, the stiffness form keeps resisting the displacement.
  for (Vec3& v : c.n.v) v = {};
  ForceTotals t2;
  ASSERT_TRUE(forces(c.b, c.n, dt, t2));
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(c.n.f[i].z, -h[i] * kw * 4 * delta, 1e-12 * kw * 4 * delta) << i;
  EXPECT_EQ(t2.hourglass_power, 0.0);
}

TEST(ShellHourglass, NoForceWithZeroQm) {
  const double h[4] = {1, -1, 1, -1}, delta = 1e-5, dt = 1e-4;
  HourglassCase c(4, 0.0);
  for (size_t i = 0; i < 4; ++i) {
    c.n.v[i] = {0.0, 0.0, h[i] * delta / dt};
    c.n.x[i] = c.n.x0[i] + dt * c.n.v[i];
  }
  ForceTotals totals;
  ASSERT_TRUE(forces(c.b, c.n, dt, totals));
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(norm(c.n.f[i]), 0.0) << i;  // the mode has zero energy without control
    EXPECT_EQ(norm(c.n.m[i]), 0.0) << i;
  }
  EXPECT_EQ(totals.hourglass_power, 0.0);
}

TEST(ShellHourglass, BendingAndMembraneStiffnessForms) {
  const double h[4] = {1, -1, 1, -1}, delta = 1e-5, dt = 1e-4, qm = 0.05;
  // Bending: wx = h delta / dt; m_x = -gamma_I QM E t^3 A BB / 192 (4 delta).
  {
    HourglassCase c(5, qm);
    for (size_t i = 0; i < 4; ++i) c.n.w[i] = {h[i] * delta / dt, 0.0, 0.0};
    ForceTotals totals;
    ASSERT_TRUE(forces(c.b, c.n, dt, totals));
    const double kb = qm * kE * kT * kT * kT * 1.0 * 2.0 / 192.0;
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(c.n.m[i].x, -h[i] * kb * 4 * delta, 1e-12 * kb * 4 * delta) << i;
      EXPECT_LE(norm(c.n.f[i]), 1e-12 * kb * 4 * delta) << i;
    }
    EXPECT_NEAR(totals.hourglass_power, -kb * 16 * delta * delta / dt, 1e-10 * kb * 16 * delta * delta / dt);
  }
  // Membrane: vx = h delta / dt (positions kept: the rates alone); f_x = -gamma_I QM E t A BB / 8 (4 delta).
  {
    HourglassCase c(4, qm);
    for (size_t i = 0; i < 4; ++i) c.n.v[i] = {h[i] * delta / dt, 0.0, 0.0};
    ForceTotals totals;
    ASSERT_TRUE(forces(c.b, c.n, dt, totals));
    const double km = qm * kE * kT * 1.0 * 2.0 / 8.0;
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(c.n.f[i].x, -h[i] * km * 4 * delta, 1e-12 * km * 4 * delta) << i;
      EXPECT_NEAR(c.n.f[i].y, 0.0, 1e-12 * km * 4 * delta) << i;
    }
    EXPECT_NEAR(totals.hourglass_power, -km * 16 * delta * delta / dt, 1e-10 * km * 16 * delta * delta / dt);
  }
}

TEST(ShellHourglass, ViscousFormResistsTheRateOnly) {
  // IHQ 1: f_z = -gamma_I QM rho c t sqrt(A) / 4 (gamma . v); none once the
  // element is held still in the displaced shape.
  const double h[4] = {1, -1, 1, -1}, delta = 1e-5, dt = 1e-4, qm = 0.1;
  HourglassCase c(1, qm);
  for (size_t i = 0; i < 4; ++i) {
    c.n.v[i] = {0.0, 0.0, h[i] * delta / dt};
    c.n.x[i] = c.n.x0[i] + dt * c.n.v[i];
  }
  ForceTotals totals;
  ASSERT_TRUE(forces(c.b, c.n, dt, totals));
  const double cw = std::sqrt(kE / (kRho * (1 - kNu * kNu)));
  const double a = qm * kRho * cw * kT * 1.0 / 4.0, rate = 4 * delta / dt;
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(c.n.f[i].z, -h[i] * a * rate, 1e-12 * a * rate) << i;
  EXPECT_NEAR(totals.hourglass_power, -a * rate * rate, 1e-10 * a * rate * rate);
  for (Vec3& v : c.n.v) v = {};
  ForceTotals t2;
  ASSERT_TRUE(forces(c.b, c.n, dt, t2));
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(c.n.f[i].z, 0.0) << i;
}

}  // namespace
}  // namespace demfem::fem
