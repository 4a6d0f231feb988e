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

}  // namespace

void Bonds::form(const Model& model, const Particles& p) {
  const size_t n = p.size();
  if (!model.bonds.empty() && model.domain.bounded && model.domain.any_periodic())
    throw Error(Status::InvalidInput,
                "*DEFINE_DE_BOND: bonds across a periodic *DEMFEM_DOMAIN are not supported; close its sides");
  for (size_t d = 0; d < model.bonds.size(); ++d) {
    const BondDefinition& def = model.bonds[d];
    const std::string what = "*DEFINE_DE_BOND " + std::to_string(d + 1) + ": ";
    auto invalid = [&](const std::string& msg) { throw Error(Status::InvalidInput, what + msg); };
    if (!(def.pbn > 0.0) || !std::isfinite(def.pbn)) invalid("PBN (the bond modulus) must be positive");
    if (!(def.pbs > 0.0) || !std::isfinite(def.pbs))
      invalid("PBS (shear / normal stiffness) must be positive");
    if (!(def.pbn_s >= 0.0) || !(def.pbs_s >= 0.0)) invalid("PBN_S and PBS_S must not be negative");
    if (!(def.sfa > 0.0) || !std::isfinite(def.sfa)) invalid("SFA (the bond radius factor) must be positive");
    if (!(def.alpha >= 0.0 && def.alpha <= 1.0)) invalid("ALPHA must lie in [0, 1]");
    if (!(def.bendsf >= 0.0) || !std::isfinite(def.bendsf)) invalid("BENDSF must not be negative");
    if (!std::isfinite(def.maxgap)) invalid("MAXGAP must be finite");

    // The members, in a uniform grid of cells wider than any bonded pair's reach.
    std::vector<uint32_t> members;
    double rmax = 0.0, gap_abs = 0.0;
    for (size_t i = 0; i < n; ++i)
      if (in_definition(def, p, i)) {
        members.push_back(static_cast<uint32_t>(i));
        rmax = std::max(rmax, p.radius[i]);
      }
    if (members.empty()) continue;
    gap_abs = def.maxgap < 0.0 ? -def.maxgap : def.maxgap * rmax;
    const double h = 2.0 * rmax + gap_abs;
    std::unordered_map<int64_t, std::vector<uint32_t>> cells;
    auto key = [&](int64_t cx, int64_t cy, int64_t cz) {
      return (cx * 73856093) ^ (cy * 19349663) ^ (cz * 83492791);
    };
    auto coord = [&](double v) { return static_cast<int64_t>(std::floor(v / h)); };
    for (uint32_t i : members) cells[key(coord(p.x[i].x), coord(p.x[i].y), coord(p.x[i].z))].push_back(i);
    std::vector<std::pair<uint32_t, uint32_t>> pairs;
    for (uint32_t i : members) {
      const int64_t cx = coord(p.x[i].x), cy = coord(p.x[i].y), cz = coord(p.x[i].z);
      for (int64_t dz = -1; dz <= 1; ++dz)
        for (int64_t dy = -1; dy <= 1; ++dy)
          for (int64_t dx = -1; dx <= 1; ++dx) {
            const auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
            if (it == cells.end()) continue;
            for (uint32_t j : it->second) {
              // Hash collisions may list far spheres: the distance decides.
              if (p.id[j] <= p.id[i]) continue;
              const double rmin = std::min(p.radius[i], p.radius[j]);
              const double gap_max = def.maxgap < 0.0 ? -def.maxgap : def.maxgap * rmin;
              const double gap = norm(p.x[j] - p.x[i]) - p.radius[i] - p.radius[j];
              if (gap <= gap_max) pairs.emplace_back(i, j);
            }
          }
    }
    // Hash collisions can list a cell twice: one bond per pair.
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (const auto& [i, j] : pairs) {
      if (std::binary_search(intact_pairs_.begin(), intact_pairs_.end(), std::make_pair(p.id[i], p.id[j])))
        continue;  // bonded by an earlier definition
      const double rb = def.sfa * std::min(p.radius[i], p.radius[j]);
      const double kn = def.pbn / (p.radius[i] + p.radius[j]);
      id_a_.push_back(p.id[i]);
      id_b_.push_back(p.id[j]);
      a_.push_back(i);
      b_.push_back(j);
      radius_.push_back(rb);
      area_.push_back(std::numbers::pi * rb * rb);
      inertia_.push_back(0.25 * std::numbers::pi * rb * rb * rb * rb);
      polar_.push_back(0.5 * std::numbers::pi * rb * rb * rb * rb);
      kn_.push_back(kn);
      ks_.push_back(def.pbs * kn);
      d0_.push_back(norm(p.x[j] - p.x[i]));
      strength_n_.push_back(def.pbn_s > 0.0 ? def.pbn_s : std::numeric_limits<double>::infinity());
      strength_s_.push_back(def.pbs_s > 0.0 ? def.pbs_s : std::numeric_limits<double>::infinity());
      alpha_.push_back(def.alpha);
      bendsf_.push_back(def.bendsf);
    }
    rebuild_intact_pairs();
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
    if (k >= broken_.size() || !broken_[k]) intact_pairs_.emplace_back(id_a_[k], id_b_[k]);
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
  const double stretch = fn_[k] / (kn_[k] * area_[k]);
  return 0.5 * fn_[k] * stretch + 0.5 * norm2(fs_[k]) / (ks_[k] * area_[k]) +
         0.5 * mn_[k] * mn_[k] / (ks_[k] * polar_[k]) + 0.5 * norm2(ms_[k]) / (kn_[k] * inertia_[k]);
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
    const double ka = kn_[k] * area_[k], ksa = ks_[k] * area_[k];
    // Forces and moments on b; tension (d > d0) pulls b back toward a.
    fn_[k] = ka * (d - d0_[k]);
    fs_[k] = turned(fs_[k], n) - (ksa * dt) * vt;
    mn_[k] -= ks_[k] * polar_[k] * wn * dt;
    ms_[k] = turned(ms_[k], n) - (kn_[k] * inertia_[k] * dt) * ws;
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
    const double r = radius_[k], bend = bendsf_[k];
    sigma_[k] = fn_[k] / area_[k] + bend * norm(ms_[k]) * r / inertia_[k];
    tau_[k] = norm(fs_[k]) / area_[k] + bend * std::abs(mn_[k]) * r / polar_[k];
    if (sigma_[k] >= strength_n_[k] || tau_[k] >= strength_s_[k]) {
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
  for (size_t k = 0; k < id_a_.size(); ++k) {
    if (broken_[k]) continue;
    const double m_eff = 1.0 / (p.inv_mass[a_[k]] + p.inv_mass[b_[k]]);
    // The shear spring acts on the spheres' rotation too (a lever r each,
    // inertia 2/5 m r^2: 3.5 times as stiff for it); several bonds per sphere
    // add up, hence the margin below the two-body limit 2 / omega.
    const double k_eff = kn_[k] * area_[k] + 3.5 * ks_[k] * area_[k];
    dt = std::min(dt, 0.3 * std::sqrt(m_eff / k_eff));
  }
  return dt;
}

}  // namespace demfem
