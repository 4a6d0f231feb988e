#include "demfem/core/forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pair_kernels.hpp"

namespace demfem {

ContactParameters ContactParameters::from(const Model& model) {
  ContactParameters cp;
  const DeControl& de = model.de;
  cp.law = de.law;
  cp.normk = de.normk;
  cp.parts = static_cast<int>(model.parts.size());
  cp.walls = static_cast<int>(model.walls.size());
  const size_t np = static_cast<size_t>(cp.parts);
  cp.bulk.resize(np);
  cp.y_eff.resize(np * np);
  cp.wall_y.resize(np);
  cp.pair.resize(np * np);
  const PairCoefficients global = model.pair_coefficients(-1, -1);
  for (size_t a = 0; a < np; ++a) {
    const Material& ma = model.materials[static_cast<size_t>(model.parts[a].material)];
    cp.bulk[a] = ma.bulk_modulus();
    cp.wall_y[a] = law::hertz_y_eff(ma.youngs, ma.poisson, ma.youngs, ma.poisson);
    const double wall_g = law::hertz_g_eff(ma.youngs, ma.poisson, ma.youngs, ma.poisson);
    for (size_t b = 0; b < np; ++b) {
      const Material& mb = model.materials[static_cast<size_t>(model.parts[b].material)];
      const double y = law::hertz_y_eff(ma.youngs, ma.poisson, mb.youngs, mb.poisson);
      const double g = law::hertz_g_eff(ma.youngs, ma.poisson, mb.youngs, mb.poisson);
      cp.y_eff[a * np + b] = y;
      ContactModel& m = cp.pair[a * np + b];
      m = make_contact_model(model.pair_coefficients(static_cast<int32_t>(a), static_cast<int32_t>(b)),
                             de.normk, de.sheark, y, g);
      if (de.capillary()) {
        m.gamma = de.gamma;
        m.capvol = de.capvol;
        m.capang = de.capang;
      }
      cp.options.tangential |= m.mu > 0.0;
      cp.options.rolling |= m.mu_r > 0.0;
      cp.options.twisting |= m.frict > 0.0;
    }
    // Walls: the global coefficients with the wall's own friction (>= 1: no sliding).
    for (const PlanarWall& w : model.walls) {
      PairCoefficients c = global;
      c.fric = w.fric >= 1.0 ? std::numeric_limits<double>::infinity() : w.fric;
      cp.wall.push_back(make_contact_model(c, de.normk, de.sheark, cp.wall_y[a], wall_g));
      cp.options.tangential |= w.fric > 0.0;
    }
  }
  // The walls use the global rolling and twisting coefficients even when
  // every pair of parts has its own.
  cp.options.tangential |= de.tangential();
  cp.options.rolling |= de.rolling();
  cp.options.twisting |= de.twisting();
  cp.options.capillary = de.capillary();
  return cp;
}

double ContactParameters::capillary_reach(double r_max) const {
  if (!options.capillary || pair.empty()) return 0.0;
  const ContactModel& m = pair[0];
  return law::capillary(r_max, r_max, m.gamma, m.capvol, m.capang).rupture;
}

namespace {

// Sphere-sphere forces, row by row over the Verlet list so that the owner's
// sums stay in registers. (A separate tight scan for the pairs in reach
// followed by the law over those was measured slower, in loose and in dense
// packings alike.) `Single`: one part, so one model and one bulk modulus,
// held in registers.
template <NormalLaw L, bool Single, bool Record>
ForceStats pair_kernel(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt,
                       bool want_energy, Vec3* __restrict record) {
  ForceStats st;
  const size_t n = p.size();
  const Vec3* __restrict x = p.x.data();
  const Vec3* __restrict v = p.v.data();
  const Vec3* __restrict w = p.w.data();
  Vec3* __restrict f = p.f.data();
  Vec3* __restrict t = p.t.data();
  const double* __restrict rad = p.radius.data();
  const double* __restrict inv_mass = p.inv_mass.data();
  const int32_t* __restrict part = p.part.data();
  const uint32_t* __restrict partner = nl.partner.data();
  const uint8_t* __restrict image = nl.image.data();
  uint8_t* __restrict touching = nl.touching.data();
  Vec3* __restrict shear = nl.shear.data();
  double* __restrict vn_prev = nl.vn_prev.data();
  Vec3* roll = nl.roll.data();
  double* twist = nl.twist.data();
  const Vec3* shift = nl.shift;
  const ContactOptions on = cp.options;
  const bool turns = on.tangential || on.rolling || on.twisting;
  const ContactModel m0 = cp.pair.empty() ? ContactModel{} : cp.pair[0];
  const double bulk0 = cp.bulk.empty() ? 0.0 : cp.bulk[0];
  const ContactModel* __restrict models = cp.pair.data();
  const double* __restrict bulk = cp.bulk.data();
  const size_t np = static_cast<size_t>(cp.parts);

  const uint32_t* __restrict row = nl.row_start.data();
  const double extra = nl.extra_range;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = rad[i], imi = inv_mass[i];
    Vec3 fi{}, ti{};
    for (uint32_t k = row[i]; k < row[i + 1]; ++k) {
      const uint32_t j = partner[k];
      const Vec3 d = xi - (x[j] + shift[image[k]]);  // from j to i
      const double r2 = norm2(d);
      const double rj = rad[j];
      const double rsum = ri + rj;
      const double reach = rsum + extra;
      auto model = [&]() -> const ContactModel& {
        return Single ? m0 : models[static_cast<size_t>(part[i]) * np + part[j]];
      };
      // Separated: the contact's history is forgotten; a linear contact's
      // dashpot gets its exit impulse (law/dashpot_step.hpp).
      auto forget = [&] {
        if (!touching[k]) return;
        touching[k] = 0;
        shear[k] = {};
        if (on.rolling) roll[k] = {};
        if (on.twisting) twist[k] = 0.0;
        if constexpr (L == NormalLaw::Linear) {
          const double dist = std::sqrt(r2);
          const Vec3 nij = (1.0 / dist) * d;
          const double kb_i = Single ? bulk0 : bulk[part[i]], kb_j = Single ? bulk0 : bulk[part[j]];
          const double fe = linear_exit_force(model(), kb_i * ri, kb_j * rj, 1.0 / (imi + inv_mass[j]),
                                              dist - rsum, dot(vi - v[j], nij), dt);
          fi += fe * nij;
          f[j] -= fe * nij;
        }
      };
      if (r2 >= reach * reach) {
        forget();
        if constexpr (Record) record[k] = {};
        continue;
      }
      const ContactModel& m = model();
      if (r2 >= rsum * rsum) {
        // in reach of a capillary bridge only
        forget();
        const double dist = std::sqrt(r2);
        const double fc = m.cohesion_apart(ri, rj, dist - rsum);
        if constexpr (Record) record[k] = {};
        if (fc != 0.0) {
          const Vec3 F = (fc / dist) * d;
          fi += F;
          f[j] -= F;
          ++st.bridges;
          if constexpr (Record) record[k] = F;
        }
        continue;
      }
      // Centres that coincide (0/0) give a zero normal and force, not a
      // NaN; the guard below stops the run there.
      const double dist = std::max(std::sqrt(r2), 1e-12 * rsum);
      // one division for 1/dist, m* = 1/(1/m_i + 1/m_j) and R*
      const double im_sum = imi + inv_mass[j];
      const double inv = 1.0 / (dist * im_sum * rsum);
      ContactInput in;
      in.n = (im_sum * rsum * inv) * d;
      in.overlap = rsum - dist;
      st.deep = std::max(st.deep, in.overlap - kDeepOverlap * std::min(ri, rj));
      in.m_eff = dist * rsum * inv;
      in.r_eff = ri * rj * dist * im_sum * inv;
      const Vec3 vr = vi - v[j];
      in.vn = dot(vr, in.n);
      in.r_i = ri;
      in.r_j = rj;
      if constexpr (L == NormalLaw::Linear) {
        in.kr_i = (Single ? bulk0 : bulk[part[i]]) * ri;
        in.kr_j = (Single ? bulk0 : bulk[part[j]]) * rj;
      }
      in.first = !touching[k];
      if constexpr (L == NormalLaw::Linear) {
        in.vn_prev = vn_prev[k];
        vn_prev[k] = in.vn;
      }
      touching[k] = 1;
      ++st.contacts;
      ContactForces c;
      if (turns) {
        const Vec3 wj = w[j];
        in.w_rel = wi - wj;
        // Levers to the contact point r - d/2, so that the torques conserve
        // angular momentum exactly.
        const double lever_i = ri - 0.5 * in.overlap, lever_j = rj - 0.5 * in.overlap;
        c = evaluate<L>(
            m, on, in, [&] { return vr - in.vn * in.n - cross(lever_i * wi + lever_j * wj, in.n); }, shear,
            roll, twist, k, dt, want_energy);
        Vec3 tj{};
        if (on.tangential) {
          const Vec3 arm = cross(in.n, c.ft);  // torque per unit lever, with a minus sign
          ti -= lever_i * arm;
          tj -= lever_j * arm;
          if (want_energy) st.elastic_energy += c.energy_t;
        }
        if (on.rolling) {
          ti += c.m_roll;
          tj -= c.m_roll;
        }
        if (on.twisting) {
          ti += c.m_twist * in.n;
          tj -= c.m_twist * in.n;
        }
        t[j] += tj;
      } else {
        c = evaluate<L>(
            m, on, in, [] { return Vec3{}; }, shear, roll, twist, k, dt, want_energy);
      }
      fi += c.force;
      f[j] -= c.force;
      if constexpr (Record) record[k] = c.force;
      st.elastic_energy += c.energy_n;
    }
    f[i] += fi;
    t[i] += ti;
  }
  return st;
}

template <NormalLaw L>
ForceStats wall_kernel(const ContactParameters& cp, const std::vector<PlanarWall>& walls, Particles& p,
                       WallContacts& wc, double dt, bool want_energy, Vec3* record) {
  ForceStats st;
  const size_t nw = walls.size();
  for (size_t c = 0; c < wc.size(); ++c) {
    const uint32_t i = wc.sphere[c];
    const PlanarWall& wall = walls[wc.wall[c]];
    const Vec3& nrm = wall.normal;
    const double ri = p.radius[i];
    const double s = dot(p.x[i] - wall.point, nrm);
    const double overlap = ri - s;
    st.deep = std::max(st.deep, overlap - kDeepOverlap * ri);
    const int32_t a = p.part[i];
    auto model = [&]() -> const ContactModel& { return cp.wall[static_cast<size_t>(a) * nw + wc.wall[c]]; };
    if (overlap <= 0.0) {
      if (record) record[c] = {};
      if (wc.touching[c]) {
        wc.touching[c] = 0;
        wc.shear[c] = {};
        if (wc.rolling) wc.roll[c] = {};
        if (wc.twisting) wc.twist[c] = 0.0;
        // the exit impulse of a linear contact's dashpot (law/dashpot_step.hpp)
        if constexpr (L == NormalLaw::Linear)
          p.f[i] += linear_exit_force(model(), cp.bulk[static_cast<size_t>(a)] * ri,
                                      std::numeric_limits<double>::infinity(), p.mass(i), -overlap,
                                      dot(p.v[i], nrm), dt) *
                    nrm;
      }
      continue;
    }
    const ContactModel& m = model();
    // A wall is a partner of infinite radius and mass, at rest.
    ContactInput in;
    in.n = nrm;
    in.overlap = overlap;
    in.m_eff = p.mass(i);
    in.r_eff = ri;
    const Vec3 vr = p.v[i];
    in.vn = dot(vr, nrm);
    in.r_i = ri;
    in.r_j = std::numeric_limits<double>::infinity();
    in.kr_i = cp.bulk[static_cast<size_t>(a)] * ri;
    in.kr_j = std::numeric_limits<double>::infinity();
    const Vec3 wi = p.w[i];
    const double lever = s;
    ContactOptions on = cp.options;
    on.tangential = on.tangential && m.mu > 0.0;
    on.capillary = false;
    in.w_rel = wi;
    in.first = !wc.touching[c];
    if constexpr (L == NormalLaw::Linear) {
      in.vn_prev = wc.vn_prev[c];
      wc.vn_prev[c] = in.vn;
    }
    wc.touching[c] = 1;
    ++st.contacts;
    auto slip = [&] { return vr - in.vn * nrm - cross(lever * wi, nrm); };
    const ContactForces f =
        evaluate<L>(m, on, in, slip, wc.shear.data(), wc.roll.data(), wc.twist.data(), c, dt, want_energy);
    if (on.tangential) {
      p.t[i] -= lever * cross(nrm, f.ft);
      if (want_energy) st.elastic_energy += f.energy_t;
    }
    if (on.rolling) p.t[i] += f.m_roll;
    if (on.twisting) p.t[i] += f.m_twist * nrm;
    p.f[i] += f.force;
    if (record) record[c] = f.force;
    st.elastic_energy += f.energy_n;
  }
  return st;
}

}  // namespace

namespace {

template <NormalLaw L, bool Single>
ForceStats pair_kernel_of(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt,
                          bool energy, Vec3* record) {
  // Recording is a template parameter: the steps that do not record run
  // the kernel without a store or a test for it.
  return record ? pair_kernel<L, Single, true>(cp, p, nl, dt, energy, record)
                : pair_kernel<L, Single, false>(cp, p, nl, dt, energy, nullptr);
}

}  // namespace

ForceStats pair_forces(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt, bool energy,
                       Vec3* record) {
  if (batch_applies(cp, nl)) return batch_pair_forces(cp, p, nl, dt, energy, record);
  return general_pair_forces(cp, p, nl, dt, energy, record);
}

ForceStats general_pair_forces(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt,
                               bool energy, Vec3* record) {
  const bool single = cp.parts == 1;
  if (cp.law == NormalLaw::Hertz)
    return single ? pair_kernel_of<NormalLaw::Hertz, true>(cp, p, nl, dt, energy, record)
                  : pair_kernel_of<NormalLaw::Hertz, false>(cp, p, nl, dt, energy, record);
  return single ? pair_kernel_of<NormalLaw::Linear, true>(cp, p, nl, dt, energy, record)
                : pair_kernel_of<NormalLaw::Linear, false>(cp, p, nl, dt, energy, record);
}

ForceStats wall_forces(const ContactParameters& cp, const std::vector<PlanarWall>& walls, Particles& p,
                       WallContacts& wc, double dt, bool energy, Vec3* record) {
  return cp.law == NormalLaw::Hertz ? wall_kernel<NormalLaw::Hertz>(cp, walls, p, wc, dt, energy, record)
                                    : wall_kernel<NormalLaw::Linear>(cp, walls, p, wc, dt, energy, record);
}

double capillary_energy(const ContactParameters& cp, const Particles& p, const NeighbourList& nl) {
  if (!cp.options.capillary) return 0.0;
  const size_t np = static_cast<size_t>(cp.parts);
  double sum = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    for (uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      const uint32_t j = nl.partner[k];
      const double ri = p.radius[i], rj = p.radius[j];
      const double dist = norm(p.x[i] - (p.x[j] + nl.shift[nl.image[k]]));
      const double reach = ri + rj + nl.extra_range;
      if (dist >= reach) continue;
      const ContactModel& m = cp.pair[static_cast<size_t>(p.part[i]) * np + static_cast<size_t>(p.part[j])];
      sum += m.cohesion_energy(ri, rj, dist - ri - rj);
    }
  return sum;
}

}  // namespace demfem
