#include "demfem/core/bonds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <unordered_map>

#include "demfem/base/status.hpp"

namespace demfem {
namespace {

constexpr uint32_t kGone = std::numeric_limits<uint32_t>::max();

bool in_definition(const BondDefinition& def, const Particles& p, size_t i) {
  return std::find(def.parts.begin(), def.parts.end(), p.part[i]) != def.parts.end() ||
         std::binary_search(def.nodes.begin(), def.nodes.end(), p.id[i]);
}

// Turns a vector that lay in the plane normal to the old bond axis into the
// plane normal to n, keeping its length (the bond turned with its spheres).
Vec3 turned(const Vec3& v, const Vec3& n) {
  const double len2 = norm2(v);
  if (len2 == 0.0) return v;
  const Vec3 t = v - dot(v, n) * n;
  const double t2 = norm2(t);
  return t2 > 0.0 ? std::sqrt(len2 / t2) * t : Vec3{};
}

// The pairs of `members` that `bonded(i, j)` accepts, each once (i the
// smaller id), from a uniform grid of cells `reach` wide.
template <class Accept>
std::vector<std::pair<uint32_t, uint32_t>> near_pairs(const Particles& p,
                                                      const std::vector<uint32_t>& members, double reach,
                                                      Accept bonded) {
  std::unordered_map<int64_t, std::vector<uint32_t>> cells;
  // Unsigned: the products wrap (a signed overflow was undefined for a
  // sphere at y = 1e13).
  auto key = [&](int64_t cx, int64_t cy, int64_t cz) {
    return static_cast<int64_t>((static_cast<uint64_t>(cx) * 73856093u) ^
                                (static_cast<uint64_t>(cy) * 19349663u) ^
                                (static_cast<uint64_t>(cz) * 83492791u));
  };
  // Clamped before the cast (a double beyond 2^63 does not convert); far
  // spheres share the outermost cells and the distance test decides.
  auto coord = [&](double v) { return static_cast<int64_t>(std::clamp(std::floor(v / reach), -1e15, 1e15)); };
  for (uint32_t i : members) cells[key(coord(p.x[i].x), coord(p.x[i].y), coord(p.x[i].z))].push_back(i);
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (uint32_t i : members) {
    const int64_t cx = coord(p.x[i].x), cy = coord(p.x[i].y), cz = coord(p.x[i].z);
    for (int64_t dz = -1; dz <= 1; ++dz)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (uint32_t j : it->second)  // hash collisions may list far spheres: the test decides
            if (p.id[j] > p.id[i] && bonded(i, j)) pairs.emplace_back(i, j);
        }
  }
  // Hash collisions can list a cell twice: one bond per pair.
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// Whether the segment from a to b crosses the triangle (Moller & Trumbore).
bool crosses(const Vec3& a, const Vec3& b, const std::array<Vec3, 3>& tri) {
  const Vec3 dir = b - a, e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
  const Vec3 pv = cross(dir, e2);
  const double det = dot(e1, pv);
  if (std::abs(det) <= 1e-300) return false;  // parallel to the triangle's plane
  const double inv = 1.0 / det;
  const Vec3 tv = a - tri[0];
  const double u = dot(tv, pv) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 qv = cross(tv, e1);
  const double v = dot(dir, qv) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = dot(e2, qv) * inv;
  return t >= 0.0 && t <= 1.0;
}

bool precracked(const BondDefinition& def, const Particles& p, uint32_t i, uint32_t j) {
  for (const auto& tri : def.precrack)
    if (crosses(p.x[i], p.x[j], tri)) return true;
  return false;
}

void check_parallel(const BondDefinition& def, const std::string& what) {
  auto invalid = [&](const std::string& msg) { throw Error(Status::InvalidInput, what + msg); };
  if (!(def.pbn > 0.0) || !std::isfinite(def.pbn)) invalid("PBN (the bond modulus) must be positive");
  if (!(def.pbs > 0.0) || !std::isfinite(def.pbs)) invalid("PBS (shear / normal stiffness) must be positive");
  if (!(def.pbn_s >= 0.0) || !(def.pbs_s >= 0.0)) invalid("PBN_S and PBS_S must not be negative");
  if (!(def.sfa > 0.0) || !std::isfinite(def.sfa)) invalid("SFA (the bond radius factor) must be positive");
  if (!(def.alpha >= 0.0 && def.alpha <= 1.0)) invalid("ALPHA must lie in [0, 1]");
  if (!(def.bendsf >= 0.0) || !std::isfinite(def.bendsf)) invalid("BENDSF must not be negative");
  if (!std::isfinite(def.maxgap)) invalid("MAXGAP must be finite");
}

void check_moduli(const BondDefinition& def, const std::string& what) {
  auto invalid = [&](const std::string& msg) { throw Error(Status::InvalidInput, what + msg); };
  if (!(def.pbk_sf > 0.0) || !std::isfinite(def.pbk_sf)) invalid("PBK_SF (scale on K) must be positive");
  if (!(def.pbs_sf > 0.0) || !std::isfinite(def.pbs_sf)) invalid("PBS_SF (scale on G) must be positive");
  if (!(def.frgk >= 0.0) || !std::isfinite(def.frgk)) invalid("FRGK must not be negative");
  if (!(def.frgs >= 0.0) || !std::isfinite(def.frgs)) invalid("FRGS must not be negative");
  if (!(def.bondr >= 1.0) || !std::isfinite(def.bondr))
    invalid("BONDR (the reach / (r1 + r2)) must be at least 1");
  if (!(def.alpha >= 0.0 && def.alpha <= 1.0)) invalid("ALPHA must lie in [0, 1]");
  if (def.dim != 2 && def.dim != 3) invalid("IDIM must be 2 (a plate) or 3 (a solid)");
  if (def.dim == 2 && !(def.thick > 0.0 && std::isfinite(def.thick)))
    invalid("IDIM 2 needs a positive THICK (the plate's thickness)");
  if (!(def.pack >= 0.0 && def.pack < 1.0))
    invalid("PACK (the solid fraction) must lie in (0, 1), or 0 to measure it");
}

}  // namespace

void Bonds::add_bond(const BondDefinition& def, const Particles& p, uint32_t i, uint32_t j) {
  id_a_.push_back(p.id[i]);
  id_b_.push_back(p.id[j]);
  a_.push_back(i);
  b_.push_back(j);
  d0_.push_back(norm(p.x[j] - p.x[i]));
  alpha_.push_back(def.alpha);
  parallel_.push_back(def.parallel ? 1 : 0);
  moduli_.push_back(def.law == BondDefinition::Law::Moduli ? 1 : 0);
  if (def.law == BondDefinition::Law::Moduli) return;  // the caller sets the rest
  const double rb = def.sfa * std::min(p.radius[i], p.radius[j]);
  const double kn = def.pbn / (p.radius[i] + p.radius[j]);  // per area
  const double area = std::numbers::pi * rb * rb;
  const double inertia = 0.25 * std::numbers::pi * rb * rb * rb * rb, polar = 2.0 * inertia;
  // SFA = 1e-308 passed the check, then the area underflowed to 0 and the
  // bond's energy was 0/0.
  if (!(inertia >= std::numeric_limits<double>::min()) || !std::isfinite(inertia))
    throw Error(Status::InvalidInput,
                "the bond of nodes " + std::to_string(p.id[i]) + " and " + std::to_string(p.id[j]) +
                    ": its radius SFA x r = " + std::to_string(rb) +
                    " gives an area or moment of inertia outside the range of a double (check SFA)");
  kn_.push_back(kn * area);
  ks_.push_back(def.pbs * kn * area);
  kb_.push_back(kn * inertia);
  kt_.push_back(def.pbs * kn * polar);
  area_.push_back(area);
  bend_n_.push_back(def.bendsf * rb / inertia);
  bend_s_.push_back(def.bendsf * rb / polar);
  strength_n_.push_back(def.pbn_s > 0.0 ? def.pbn_s : std::numeric_limits<double>::infinity());
  strength_s_.push_back(def.pbs_s > 0.0 ? def.pbs_s : std::numeric_limits<double>::infinity());
  inv_energy_n_.push_back(0.0);
  inv_energy_s_.push_back(0.0);
}

void Bonds::add_moduli_bonds(const BondDefinition& def, const Model& model, const Particles& p,
                             const std::vector<uint32_t>& members,
                             const std::vector<std::pair<uint32_t, uint32_t>>& pairs,
                             const std::string& what) {
  auto invalid = [&](const std::string& msg) { throw Error(Status::InvalidInput, what + msg); };
  const bool plate = def.dim == 2;
  auto volume = [&](uint32_t i) {
    const double r = p.radius[i];
    return plate ? std::numbers::pi * r * r * def.thick : 4.0 / 3.0 * std::numbers::pi * r * r * r;
  };
  if (plate)
    for (uint32_t i : members)
      if (std::abs(p.x[i].z - p.x[members[0]].z) > 1e-6 * p.radius[members[0]])
        invalid("IDIM 2: the spheres must lie in one plane z = const (node " + std::to_string(p.id[i]) +
                " is off the plane of node " + std::to_string(p.id[members[0]]) + ")");
  // The solid fraction: given, or the spheres' volume over their bounding box.
  double pack = def.pack;
  if (pack == 0.0) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    double solid = 0.0;
    for (uint32_t i : members) {
      const double r = p.radius[i];
      lo = {std::min(lo.x, p.x[i].x - r), std::min(lo.y, p.x[i].y - r), std::min(lo.z, p.x[i].z - r)};
      hi = {std::max(hi.x, p.x[i].x + r), std::max(hi.y, p.x[i].y + r), std::max(hi.z, p.x[i].z + r)};
      solid += volume(i);
    }
    const double box = (hi.x - lo.x) * (hi.y - lo.y) * (plate ? def.thick : hi.z - lo.z);
    pack = solid / box;
    if (!(pack > 0.0 && pack < 1.0))
      invalid("PACK cannot be measured from the bounding box of the bonded spheres (it gives " +
              std::to_string(pack) + "); give it");
  }
  // Per sphere: its half of the bonds' sum of l^2 and of l, over the volume it stands for.
  std::vector<double> s(p.size(), 0.0), c(p.size(), 0.0);
  for (const auto& [i, j] : pairs) {
    const double l = norm(p.x[j] - p.x[i]);
    s[i] += 0.5 * l * l;
    s[j] += 0.5 * l * l;
    c[i] += 0.5 * l;
    c[j] += 0.5 * l;
  }
  // The bonds crossing a unit area of a plane: sum l <|cos|> / V.
  const double mean_cos = plate ? 2.0 / std::numbers::pi : 0.5;
  for (uint32_t i : members) {
    const double v = volume(i) / pack;
    s[i] /= v;
    c[i] *= mean_cos / v;
  }
  auto moduli = [&](uint32_t i) {
    const Material& mat =
        model.materials[static_cast<size_t>(model.parts[static_cast<size_t>(p.part[i])].material)];
    const double e = mat.youngs, nu = mat.poisson;
    if (!(e > 0.0) || !(nu > -1.0 && nu < 0.5))
      invalid("the material of part " + std::to_string(model.parts[static_cast<size_t>(p.part[i])].id) +
              " needs E > 0 and -1 < PR < 0.5 for the bonds' moduli");
    return std::make_pair(def.pbk_sf * e / (3.0 * (1.0 - 2.0 * nu)), def.pbs_sf * e / (2.0 * (1.0 + nu)));
  };
  for (const auto& [i, j] : pairs) {
    const auto [ki, gi] = moduli(i);
    const auto [kj, gj] = moduli(j);
    const double k = 0.5 * (ki + kj), g = 0.5 * (gi + gj), sb = 0.5 * (s[i] + s[j]);
    double kn, ks;
    if (plate) {
      // Plane stress: lambda' = 2 G nu / (1 - nu).
      const double nu = (3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g));
      const double lambda = 2.0 * g * nu / (1.0 - nu);
      kn = 4.0 * (lambda + g) / sb;
      ks = 4.0 * (g - lambda) / sb;
    } else {
      kn = 9.0 * k / sb;
      ks = (10.0 * g - 6.0 * k) / sb;
    }
    if (ks < -1e-12 * kn) {
      const double nu = (3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g));
      invalid(
          "Poisson's ratio " + std::to_string(nu) + " (from K and G with PBK_SF and PBS_SF) is above " +
          (plate ? "1/3" : "1/4") +
          ", which springs between pairs of spheres cannot give (their shear stiffness would be negative)");
    }
    ks = std::max(ks, 0.0);
    add_bond(def, p, i, j);
    const double r = std::min(p.radius[i], p.radius[j]);
    const double cb = 0.5 * (c[i] + c[j]);
    kn_.push_back(kn);
    ks_.push_back(ks);
    kb_.push_back(0.0);
    kt_.push_back(0.0);
    area_.push_back(std::numbers::pi * r * r);  // for the stresses written out only
    bend_n_.push_back(0.0);
    bend_s_.push_back(0.0);
    strength_n_.push_back(std::numeric_limits<double>::infinity());
    strength_s_.push_back(std::numeric_limits<double>::infinity());
    inv_energy_n_.push_back(def.frgk > 0.0 ? cb / def.frgk : 0.0);
    inv_energy_s_.push_back(def.frgs > 0.0 ? cb / def.frgs : 0.0);
  }
}

void Bonds::form(const Model& model, const Particles& p) {
  const size_t n = p.size();
  if (!model.bonds.empty() && model.domain.bounded && model.domain.any_periodic())
    throw Error(Status::InvalidInput,
                "*DEFINE_DE_BOND: bonds across a periodic *DEMFEM_DOMAIN are not supported; close its sides");
  std::vector<std::pair<int64_t, int64_t>> formed;  // sorted, of the earlier definitions
  for (size_t d = 0; d < model.bonds.size(); ++d) {
    const BondDefinition& def = model.bonds[d];
    const bool moduli = def.law == BondDefinition::Law::Moduli;
    // Numbered among all bond definitions, in the deck's order.
    const std::string what =
        std::string(moduli ? "*DEFINE_DE_HBOND " : "*DEFINE_DE_BOND ") + std::to_string(d + 1) + ": ";
    if (moduli)
      check_moduli(def, what);
    else
      check_parallel(def, what);

    std::vector<uint32_t> members;
    double rmax = 0.0;
    for (size_t i = 0; i < n; ++i)
      if (in_definition(def, p, i)) {
        members.push_back(static_cast<uint32_t>(i));
        rmax = std::max(rmax, p.radius[i]);
      }
    if (members.empty()) continue;
    std::vector<std::pair<uint32_t, uint32_t>> pairs;
    if (moduli) {
      pairs = near_pairs(p, members, 2.0 * def.bondr * rmax, [&](uint32_t i, uint32_t j) {
        return norm(p.x[j] - p.x[i]) <= def.bondr * (p.radius[i] + p.radius[j]);
      });
    } else {
      const double gap_abs = def.maxgap < 0.0 ? -def.maxgap : def.maxgap * rmax;
      pairs = near_pairs(p, members, 2.0 * rmax + gap_abs, [&](uint32_t i, uint32_t j) {
        const double rmin = std::min(p.radius[i], p.radius[j]);
        const double gap_max = def.maxgap < 0.0 ? -def.maxgap : def.maxgap * rmin;
        return norm(p.x[j] - p.x[i]) - p.radius[i] - p.radius[j] <= gap_max;
      });
    }
    // Not across a pre-crack, and not twice (bonded by an earlier definition).
    std::erase_if(pairs, [&](const std::pair<uint32_t, uint32_t>& ij) {
      return precracked(def, p, ij.first, ij.second) ||
             std::binary_search(formed.begin(), formed.end(),
                                std::make_pair(p.id[ij.first], p.id[ij.second]));
    });
    if (moduli)
      add_moduli_bonds(def, model, p, members, pairs, what);
    else
      for (const auto& [i, j] : pairs) add_bond(def, p, i, j);
    formed.clear();
    for (size_t k = 0; k < id_a_.size(); ++k) formed.emplace_back(id_a_[k], id_b_[k]);
    std::sort(formed.begin(), formed.end());
  }
  const size_t m = id_a_.size();
  fn_.assign(m, 0.0);
  mn_.assign(m, 0.0);
  fs_.assign(m, Vec3{});
  ms_.assign(m, Vec3{});
  broken_.assign(m, 0);
  sigma_.assign(m, 0.0);
  tau_.assign(m, 0.0);
  stats_.intact = static_cast<int64_t>(m);
  rebuild_intact_pairs();
  changed_ = false;
}

void Bonds::rebuild_intact_pairs() {
  intact_pairs_.clear();
  for (size_t k = 0; k < id_a_.size(); ++k)
    if ((k >= broken_.size() || !broken_[k]) && !parallel_[k]) intact_pairs_.emplace_back(id_a_[k], id_b_[k]);
  std::sort(intact_pairs_.begin(), intact_pairs_.end());
}

void Bonds::remap(const Particles& p) {
  bool dirty = changed_;  // broke since the last rebuild
  changed_ = false;
  if (id_a_.empty()) return;
  std::vector<std::pair<int64_t, uint32_t>> index(p.size());
  for (size_t i = 0; i < p.size(); ++i) index[i] = {p.id[i], static_cast<uint32_t>(i)};
  std::sort(index.begin(), index.end());
  auto local = [&](int64_t id) {
    const auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(id, uint32_t{0}));
    return it != index.end() && it->first == id ? it->second : kGone;
  };
  for (size_t k = 0; k < id_a_.size(); ++k) {
    a_[k] = local(id_a_[k]);
    b_[k] = local(id_b_[k]);
    if ((a_[k] == kGone || b_[k] == kGone) && !broken_[k]) {
      broken_[k] = 2;  // a sphere left the model: the bond goes with it
      --stats_.intact;
      dirty = true;
    }
  }
  if (dirty) rebuild_intact_pairs();
}

double Bonds::held_energy(size_t k) const {
  double e = 0.5 * fn_[k] * fn_[k] / kn_[k];
  if (ks_[k] > 0.0) e += 0.5 * norm2(fs_[k]) / ks_[k];
  if (kt_[k] > 0.0) e += 0.5 * mn_[k] * mn_[k] / kt_[k];
  if (kb_[k] > 0.0) e += 0.5 * norm2(ms_[k]) / kb_[k];
  return e;
}

void Bonds::add_forces(Particles& p, double dt, bool energy) {
  const size_t m = id_a_.size();
  Vec3* __restrict f = p.f.data();
  Vec3* __restrict t = p.t.data();
  const Vec3* __restrict x = p.x.data();
  const Vec3* __restrict v = p.v.data();
  const Vec3* __restrict w = p.w.data();
  double held = 0.0;
  for (size_t k = 0; k < m; ++k) {
    if (broken_[k]) continue;
    const uint32_t a = a_[k], b = b_[k];
    const Vec3 ab = x[b] - x[a];
    const double d = norm(ab);
    const Vec3 n = (1.0 / d) * ab;
    const double ra = p.radius[a], rb = p.radius[b];
    // The contact point: the middle of the gap.
    const Vec3 xc = x[a] + (ra + 0.5 * (d - ra - rb)) * n;
    const Vec3 va = v[a] + cross(w[a], xc - x[a]), vb = v[b] + cross(w[b], xc - x[b]);
    const Vec3 vrel = vb - va;
    const double vn = dot(vrel, n);
    const Vec3 vt = vrel - vn * n;
    const Vec3 wrel = w[b] - w[a];
    const double wn = dot(wrel, n);
    const Vec3 ws = wrel - wn * n;
    const double ka = kn_[k], ksa = ks_[k];
    // Forces and moments on b; tension (d > d0) pulls b back toward a.
    fn_[k] = ka * (d - d0_[k]);
    fs_[k] = turned(fs_[k], n) - (ksa * dt) * vt;
    mn_[k] -= kt_[k] * wn * dt;
    ms_[k] = turned(ms_[k], n) - (kb_[k] * dt) * ws;
    Vec3 force = -fn_[k] * n + fs_[k];
    if (alpha_[k] > 0.0) {
      const double m_eff = 1.0 / (p.inv_mass[a] + p.inv_mass[b]);
      force -= (2.0 * alpha_[k] * std::sqrt(m_eff * ka) * vn) * n +
               (2.0 * alpha_[k] * std::sqrt(m_eff * ksa)) * vt;
    }
    const Vec3 moment = mn_[k] * n + ms_[k];
    f[b] += force;
    f[a] -= force;
    t[b] += cross(xc - x[b], force) + moment;
    t[a] -= cross(xc - x[a], force) + moment;
    sigma_[k] = fn_[k] / area_[k] + bend_n_[k] * norm(ms_[k]);
    tau_[k] = norm(fs_[k]) / area_[k] + bend_s_[k] * std::abs(mn_[k]);
    // Moduli bonds: the energy in tension and in shear against their critical values.
    double fracture = 0.0;
    if (inv_energy_n_[k] > 0.0 && fn_[k] > 0.0) fracture += 0.5 * fn_[k] * fn_[k] / ka * inv_energy_n_[k];
    if (inv_energy_s_[k] > 0.0) fracture += 0.5 * norm2(fs_[k]) / ksa * inv_energy_s_[k];
    if (sigma_[k] >= strength_n_[k] || tau_[k] >= strength_s_[k] || fracture >= 1.0) {
      broken_[k] = 1;
      ++stats_.broken;
      --stats_.intact;
      stats_.released_energy += held_energy(k);
      changed_ = true;
    } else if (energy) {
      held += held_energy(k);
    }
  }
  if (energy) stats_.elastic_energy = held;
}

double Bonds::stable_time_step(const Particles& p) const {
  double dt = std::numeric_limits<double>::infinity();
  // Moduli bonds: many per sphere, so a bound on the highest frequency of
  // the springs on each sphere (Gershgorin's, over the rows of M^-1/2 K
  // M^-1/2: the sphere's translation and rotation, the bond's lever arms).
  std::vector<double> row_t, row_r;
  for (size_t k = 0; k < id_a_.size(); ++k) {
    if (broken_[k]) continue;
    const uint32_t a = a_[k], b = b_[k];
    if (!moduli_[k]) {
      const double m_eff = 1.0 / (p.inv_mass[a] + p.inv_mass[b]);
      // The shear spring acts on the spheres' rotation too (a lever r each,
      // inertia 2/5 m r^2: 3.5 times as stiff for it); several bonds per sphere
      // add up, hence the margin below the two-body limit 2 / omega.
      const double k_eff = kn_[k] + 3.5 * ks_[k];
      dt = std::min(dt, 0.3 * std::sqrt(m_eff / k_eff));
      continue;
    }
    if (row_t.empty()) row_t.assign(p.size(), 0.0), row_r.assign(p.size(), 0.0);
    const double la = p.radius[a] + 0.5 * (d0_[k] - p.radius[a] - p.radius[b]), lb = d0_[k] - la;
    const double kmax = std::max(kn_[k], ks_[k]), ksh = ks_[k];
    const double sma = std::sqrt(p.inv_mass[a]), smb = std::sqrt(p.inv_mass[b]);
    const double sia = std::sqrt(p.inv_inertia[a]), sib = std::sqrt(p.inv_inertia[b]);
    row_t[a] += sma * (kmax * (sma + smb) + ksh * (la * sia + lb * sib));
    row_t[b] += smb * (kmax * (sma + smb) + ksh * (la * sia + lb * sib));
    row_r[a] += sia * la * ksh * (la * sia + lb * sib + sma + smb);
    row_r[b] += sib * lb * ksh * (la * sia + lb * sib + sma + smb);
  }
  for (size_t i = 0; i < row_t.size(); ++i) {
    const double omega2 = std::max(row_t[i], row_r[i]);
    if (omega2 > 0.0) dt = std::min(dt, 0.9 * 2.0 / std::sqrt(omega2));
  }
  return dt;
}

}  // namespace demfem
