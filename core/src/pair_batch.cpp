// The sphere-sphere kernel of the common cases: either normal law (LS-DYNA's
// linear spring-dashpot or Hertz-Mindlin), with history, sliding friction or
// none, rolling resistance or none; no twisting or cohesion (a hopper, a
// silo, a chute, a triaxial specimen, an LS-DYNA deck with FRICR). The
// general kernel of forces.cpp follows one contact from its partner's
// position to its force before the next: a chain of square roots and a
// division that the processor waits out contact by contact. Here the list is
// scanned first for the pairs in contact, gathered into a batch, and the
// batch goes through the law stage by stage (geometry, normal, tangential,
// rolling, forces) in loops whose iterations do not depend on each other, so
// the roots and divisions of many contacts are in flight at once. The forces
// are then added in the list's order, as the general kernel adds them: the
// same pairs, the same law, the same sums.
//
// The linear law's dashpot has a history and an exit impulse
// (law/dashpot_step.hpp): a pair that stopped touching on this step gets a
// force of its own, added where the general kernel adds it, so it takes its
// place in the batch too (an "exit" entry) and the stages leave its springs
// at zero.
//
// Nothing is allocated: the batch lives on the stack.
#include <algorithm>
#include <cmath>
#include <limits>

#include "demfem/core/forces.hpp"
#include "pair_kernels.hpp"

namespace demfem {
namespace {

constexpr int kBatch = 64;

// One batch of contacts, structure of arrays [kBatch].
struct Batch {
  int size = 0;
  uint32_t k[kBatch];  // list slot
  uint32_t i[kBatch], j[kBatch];
  uint8_t first[kBatch];                      // the contact's first step (the linear dashpot's onset)
  uint8_t exit[kBatch];                       // the first step apart of a linear contact (its exit impulse)
  double dx[kBatch], dy[kBatch], dz[kBatch];  // x_i - x_j (the image's)
  double r2[kBatch];
  // geometry
  double nx[kBatch], ny[kBatch], nz[kBatch];
  double overlap[kBatch], m_eff[kBatch], r_eff[kBatch], vn[kBatch];
  // law
  double fn[kBatch], kt[kBatch], gt[kBatch], kn[kBatch];
  double spring2[kBatch], limit[kBatch], scale[kBatch];  // Coulomb's limit
  double vrx[kBatch], vry[kBatch], vrz[kBatch];          // v_i - v_j (geometry, for the slip)
  double lever_i[kBatch], lever_j[kBatch];               // r - d/2 (tangential, for the torques)
  // gathered from the spheres and the list for the arithmetic loops
  double rsum[kBatch], rprod[kBatch], rmin[kBatch], im_sum[kBatch];
  double excess[kBatch];                      // overlap - kDeepOverlap r_min (the blow-up guard's)
  double wx[kBatch], wy[kBatch], wz[kBatch];  // lever_i w_i + lever_j w_j
  double sx[kBatch], sy[kBatch], sz[kBatch];  // the spring xi
  double mu[kBatch];
  double kr_i[kBatch], kr_j[kBatch],
      vn_prev[kBatch];                           // linear law: k r of each sphere, the dashpot's history
  double mrx[kBatch], mry[kBatch], mrz[kBatch];  // rolling torque on i
};

template <NormalLaw L, bool Single, bool Record, bool Tangential, bool Rolling>
struct PairBatch {
  static constexpr bool kLinear = L == NormalLaw::Linear;
  const ContactParameters& cp;
  Particles& p;
  NeighbourList& nl;
  double dt;
  bool want_energy;
  Vec3* __restrict record;
  ForceStats st;
  Batch b;
  bool periodic = false;
  // The owner whose force sum is open (the general kernel adds an owner's
  // forces up in its row and puts them on it at the row's end).
  uint32_t open = 0;
  Vec3 fi{}, ti{};

  const ContactModel& model(uint32_t i, uint32_t j) const {
    return Single ? cp.pair[0]
                  : cp.pair[static_cast<size_t>(p.part[i]) * static_cast<size_t>(cp.parts) + p.part[j]];
  }
  double bulk(uint32_t i) const { return Single ? cp.bulk[0] : cp.bulk[static_cast<size_t>(p.part[i])]; }

  void close_owner(uint32_t next) {
    p.f[open] += fi;
    p.t[open] += ti;
    fi = ti = {};
    open = next;
  }

  void run() {
    if (p.size() == 0) return;
    // Without a periodic axis every image is the sphere itself: the scan
    // reads no image code and adds no shift.
    for (const Vec3& s : nl.shift) periodic = periodic || norm2(s) > 0.0;
    if (periodic)
      scan<true>();
    else
      scan<false>();
    flush();
    close_owner(0);
  }

  template <bool Periodic>
  void scan() {
    const size_t n = p.size();
    const Vec3* __restrict x = p.x.data();
    const double* __restrict rad = p.radius.data();
    const uint32_t* __restrict row = nl.row_start.data();
    const uint32_t* __restrict partner = nl.partner.data();
    const uint8_t* __restrict image = nl.image.data();
    uint8_t* __restrict touching = nl.touching.data();
    Vec3* __restrict shear = nl.shear.data();
    Vec3* __restrict roll = nl.roll.data();
    const Vec3* shift = nl.shift;
    for (size_t i = 0; i < n; ++i) {
      const Vec3 xi = x[i];
      const double ri = rad[i];
      for (uint32_t k = row[i]; k < row[i + 1]; ++k) {
        const uint32_t j = partner[k];
        const Vec3 d = Periodic ? xi - (x[j] + shift[image[k]]) : xi - x[j];
        const double r2 = norm2(d);
        const double rsum = ri + rad[j];
        // Without a branch on it: whether a pair of a flowing packing
        // touches is a coin toss the processor would guess wrong every
        // other time. Each pair takes the next place in the batch; only a
        // touching one (or a linear contact's first step apart) keeps it.
        const bool hit = r2 < rsum * rsum;
        const uint8_t was = touching[k];
        // Separated: the contact's history is forgotten (rare: a branch
        // that guesses right).
        const bool gone = was & !hit;
        if (gone) {
          touching[k] = 0;
          shear[k] = {};
          if constexpr (Rolling) roll[k] = {};
        }
        if constexpr (Record) record[k] = {};  // a contact's force replaces it (apply)
        const int q = b.size;
        b.k[q] = k;
        b.i[q] = static_cast<uint32_t>(i);
        b.j[q] = j;
        if constexpr (kLinear) {  // only the linear dashpot reads them
          b.first[q] = !was;
          b.exit[q] = gone;
        }
        b.dx[q] = d.x;
        b.dy[q] = d.y;
        b.dz[q] = d.z;
        b.r2[q] = r2;
        b.size += hit | (kLinear & gone);
        if (b.size == kBatch) flush();
      }
    }
  }

  void flush() {
    const int m = b.size;
    if (m == 0) return;
    // The springs of the batch's contacts: read and written by the
    // tangential stage, after the geometry and the normal law, by which time
    // they have arrived (the list's springs do not fit the cache of a large
    // packing, and their slots skip the pairs apart).
    if constexpr (Tangential) {
      Vec3* shear = nl.shear.data();
      for (int q = 0; q < m; ++q) __builtin_prefetch(&shear[b.k[q]], 1);
    }
    geometry(m);
    if constexpr (kLinear)
      normal_linear(m);
    else
      normal_hertz(m);
    if constexpr (Tangential) tangential(m);
    if constexpr (Rolling) rolling(m);
    apply(m);
    b.size = 0;
  }

  // n, the overlap, m* and R*, vn: one division for 1/dist, m* and R*.
  // What the spheres hold is gathered first, in a loop of loads; the
  // arithmetic then runs on the batch's arrays alone, where the compiler
  // puts several contacts in one vector (the roots and the division are
  // what a contact waits for).
  void geometry(int m) {
    const double* __restrict rad = p.radius.data();
    const double* __restrict im = p.inv_mass.data();
    const Vec3* __restrict v = p.v.data();
    for (int q = 0; q < m; ++q) {
      const uint32_t i = b.i[q], j = b.j[q];
      const double ri = rad[i], rj = rad[j];
      b.rsum[q] = ri + rj;
      b.rprod[q] = ri * rj;
      b.rmin[q] = std::min(ri, rj);
      b.im_sum[q] = im[i] + im[j];
      const Vec3 vr = v[i] - v[j];
      b.vrx[q] = vr.x;
      b.vry[q] = vr.y;
      b.vrz[q] = vr.z;
    }
    for (int q = 0; q < m; ++q) {
      const double rsum = b.rsum[q], im_sum = b.im_sum[q];
      const double dist = std::max(std::sqrt(b.r2[q]), 1e-12 * rsum);
      const double inv = 1.0 / (dist * im_sum * rsum);
      const double s = im_sum * rsum * inv;
      const double nx = s * b.dx[q], ny = s * b.dy[q], nz = s * b.dz[q];
      b.nx[q] = nx;
      b.ny[q] = ny;
      b.nz[q] = nz;
      const double overlap = rsum - dist;
      b.overlap[q] = overlap;
      const double excess = overlap - kDeepOverlap * b.rmin[q];
      b.excess[q] = kLinear && b.exit[q] ? -std::numeric_limits<double>::infinity() : excess;
      b.m_eff[q] = dist * rsum * inv;
      b.r_eff[q] = b.rprod[q] * dist * im_sum * inv;
      b.vn[q] = b.vrx[q] * nx + b.vry[q] * ny + b.vrz[q] * nz;
    }
    // The blow-up guard's maximum in a loop of its own: a running maximum
    // would keep the loop above from being vectorized.
    double deep = st.deep;
    for (int q = 0; q < m; ++q) deep = std::max(deep, b.excess[q]);
    st.deep = deep;
  }

  // Hertz's spring and dashpot (law::hertz_contact): Fn = kn d - gn vn.
  void normal_hertz(int m) {
    for (int q = 0; q < m; ++q) {
      const law::HertzConstants& h = model(b.i[q], b.j[q]).hertz;
      const double sqrt_rd = std::sqrt(b.r_eff[q] * b.overlap[q]);
      const law::SpringDashpots sd = law::hertz_contact(h, sqrt_rd, b.m_eff[q]);
      b.fn[q] = sd.kn * b.overlap[q] - sd.gn * b.vn[q];
      b.kn[q] = sd.kn;
      b.kt[q] = sd.kt;
      b.gt[q] = sd.gt;
    }
  }

  // LS-DYNA's linear spring and its dashpot at the end of the step, weighted
  // on the contact's first step (evaluate() in contact_model.hpp, the same
  // arithmetic). The dashpot's history, vn a step before, is read and
  // replaced by this step's vn; an exit entry leaves it as it was.
  void normal_linear(int m) {
    const double* __restrict rad = p.radius.data();
    double* __restrict vn_prev = nl.vn_prev.data();
    for (int q = 0; q < m; ++q) {
      const uint32_t i = b.i[q], j = b.j[q];
      b.kr_i[q] = bulk(i) * rad[i];
      b.kr_j[q] = bulk(j) * rad[j];
      b.vn_prev[q] = vn_prev[b.k[q]];
    }
    for (int q = 0; q < m; ++q) {
      const ContactModel& mdl = model(b.i[q], b.j[q]);
      const double overlap = b.overlap[q], vn = b.vn[q], m_eff = b.m_eff[q];
      const law::SpringDashpots sd =
          law::linear_contact(mdl.linear, law::linear_stiffness(b.kr_i[q], b.kr_j[q], mdl.normk), m_eff);
      const double spring = sd.kn * overlap;
      double fn = spring;
      if (sd.gn != 0.0) {
        const bool first = b.first[q];
        const double change = first ? spring : sd.kn * (-vn * dt);
        const double vd = law::dashpot_velocity(vn, first ? vn : b.vn_prev[q], change, m_eff, dt);
        fn -= (first ? sd.gn * law::onset_weight(overlap, vn, dt) : sd.gn) * vd;
      }
      b.fn[q] = fn;
      b.kn[q] = sd.kn;
      b.kt[q] = sd.kt;
      b.gt[q] = sd.gt;
    }
    for (int q = 0; q < m; ++q) vn_prev[b.k[q]] = b.exit[q] ? b.vn_prev[q] : b.vn[q];
  }

  // The spring with history and Coulomb's limit (law::tangential_force, its
  // steps) on the slip at the contact point, levers r - d/2. The spins and
  // springs are gathered, the law runs on the batch's arrays (a vector of
  // contacts at a time; whether one slides is a select, not a branch: it
  // changes from one contact to the next in a flow), the springs go back.
  void tangential(int m) {
    const double* __restrict rad = p.radius.data();
    const Vec3* __restrict w = p.w.data();
    Vec3* __restrict shear = nl.shear.data();
    for (int q = 0; q < m; ++q) {
      const uint32_t i = b.i[q], j = b.j[q];
      const double lever_i = rad[i] - 0.5 * b.overlap[q], lever_j = rad[j] - 0.5 * b.overlap[q];
      b.lever_i[q] = lever_i;
      b.lever_j[q] = lever_j;
      const Vec3 wl = lever_i * w[i] + lever_j * w[j];
      b.wx[q] = wl.x;
      b.wy[q] = wl.y;
      b.wz[q] = wl.z;
      const Vec3 xi = shear[b.k[q]];
      b.sx[q] = xi.x;
      b.sy[q] = xi.y;
      b.sz[q] = xi.z;
      if constexpr (!Single) b.mu[q] = model(i, j).mu;
    }
    const double mu0 = cp.pair[0].mu;
    for (int q = 0; q < m; ++q) {
      const Vec3 nrm{b.nx[q], b.ny[q], b.nz[q]};
      const Vec3 vr{b.vrx[q], b.vry[q], b.vrz[q]};
      const Vec3 vt = vr - b.vn[q] * nrm - cross(Vec3{b.wx[q], b.wy[q], b.wz[q]}, nrm);
      Vec3 xi{b.sx[q], b.sy[q], b.sz[q]};
      law::advance_spring(xi, nrm, vt, dt);
      const double spring2 = b.kt[q] * b.kt[q] * norm2(xi);
      const double limit = (Single ? mu0 : b.mu[q]) * std::fabs(b.fn[q]);
      b.spring2[q] = spring2;
      b.limit[q] = limit;
      b.sx[q] = xi.x;
      b.sy[q] = xi.y;
      b.sz[q] = xi.z;
      // kept in the geometry's arrays, done with: the slip, then the force
      b.dx[q] = vt.x;
      b.dy[q] = vt.y;
      b.dz[q] = vt.z;
    }
    for (int q = 0; q < m; ++q) b.scale[q] = law::coulomb_scale(b.spring2[q], b.limit[q]);
    for (int q = 0; q < m; ++q) {
      const double scale = b.scale[q];
      const Vec3 xi{scale * b.sx[q], scale * b.sy[q], scale * b.sz[q]};
      b.sx[q] = xi.x;
      b.sy[q] = xi.y;
      b.sz[q] = xi.z;
      const Vec3 ft = law::spring_force(xi, {b.dx[q], b.dy[q], b.dz[q]}, b.kt[q], b.gt[q],
                                        law::slides(b.spring2[q], b.limit[q]));
      b.dx[q] = ft.x;
      b.dy[q] = ft.y;
      b.dz[q] = ft.z;
    }
    // an exit entry's spring stays forgotten
    for (int q = 0; q < m; ++q)
      shear[b.k[q]] = kLinear && b.exit[q] ? Vec3{} : Vec3{b.sx[q], b.sy[q], b.sz[q]};
  }

  // The EPSD2 torque spring (law::rolling_torque) on w_i - w_j, one contact
  // after another: its steps are short and its branches (a spring at zero,
  // the limit) guess right in a packing; what the batch buys is that the
  // contacts' roots overlap.
  void rolling(int m) {
    const Vec3* __restrict w = p.w.data();
    Vec3* __restrict roll = nl.roll.data();
    const double mu_r0 = cp.pair[0].mu_r;
    for (int q = 0; q < m; ++q) {
      const uint32_t i = b.i[q], j = b.j[q], k = b.k[q];
      const double mu_r = Single ? mu_r0 : model(i, j).mu_r;
      Vec3 spring = roll[k];
      const Vec3 mr = law::rolling_torque(spring, {b.nx[q], b.ny[q], b.nz[q]}, w[i] - w[j], b.kn[q], mu_r,
                                          b.r_eff[q], b.fn[q], dt);
      b.mrx[q] = mr.x;
      b.mry[q] = mr.y;
      b.mrz[q] = mr.z;
      roll[k] = kLinear && b.exit[q] ? Vec3{} : spring;
    }
  }

  // A linear contact's first step apart: the exit impulse of its dashpot
  // (linear_exit_force), with the general kernel's normal and m*.
  void exit_impulse(uint32_t i, uint32_t j, uint32_t k, double r2) {
    const Vec3* __restrict x = p.x.data();
    const Vec3 d = periodic ? x[i] - (x[j] + nl.shift[nl.image[k]]) : x[i] - x[j];
    const double ri = p.radius[i], rj = p.radius[j];
    const double dist = std::sqrt(r2);
    const Vec3 nij = (1.0 / dist) * d;
    const double fe =
        linear_exit_force(model(i, j), bulk(i) * ri, bulk(j) * rj, 1.0 / (p.inv_mass[i] + p.inv_mass[j]),
                          dist - (ri + rj), dot(p.v[i] - p.v[j], nij), dt);
    fi += fe * nij;
    p.f[j] -= fe * nij;
  }

  // The forces and torques, in the list's order.
  void apply(int m) {
    Vec3* __restrict f = p.f.data();
    Vec3* __restrict t = p.t.data();
    uint8_t* __restrict touching = nl.touching.data();
    const Vec3* __restrict shear = nl.shear.data();
    for (int q = 0; q < m; ++q) {
      const uint32_t i = b.i[q], j = b.j[q], k = b.k[q];
      if (i != open) close_owner(i);
      if constexpr (kLinear) {
        if (b.exit[q]) {
          exit_impulse(i, j, k, b.r2[q]);
          continue;
        }
      }
      const Vec3 nrm{b.nx[q], b.ny[q], b.nz[q]};
      touching[k] = 1;
      ++st.contacts;
      Vec3 force = b.fn[q] * nrm;
      // With rolling, j's torque is summed as the general kernel sums it
      // (tangential, then rolling, then onto j); without, straight onto j.
      Vec3 tj{};
      if constexpr (Tangential) {
        const Vec3 ft{b.dx[q], b.dy[q], b.dz[q]};
        force += ft;
        const double lever_i = b.lever_i[q], lever_j = b.lever_j[q];
        const Vec3 arm = cross(nrm, ft);  // torque per unit lever, with a minus sign
        ti -= lever_i * arm;
        if constexpr (Rolling)
          tj -= lever_j * arm;
        else
          t[j] -= lever_j * arm;
        if (want_energy) st.elastic_energy += 0.5 * b.kt[q] * norm2(shear[k]);
      }
      if constexpr (Rolling) {
        const Vec3 mr{b.mrx[q], b.mry[q], b.mrz[q]};
        ti += mr;
        tj -= mr;
        t[j] += tj;
      }
      fi += force;
      f[j] -= force;
      if constexpr (Record) record[k] = force;
      if (want_energy) {
        if constexpr (kLinear)
          st.elastic_energy += law::LinearNormal{b.kn[q], 0.0}.energy(b.overlap[q]);
        else
          st.elastic_energy += law::HertzNormal{b.kn[q], 0.0}.energy(b.overlap[q]);
      }
    }
  }
};

template <NormalLaw L, bool Single, bool Record, bool Tangential, bool Rolling>
ForceStats run_batch(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt, bool energy,
                     Vec3* record) {
  PairBatch<L, Single, Record, Tangential, Rolling> k{cp, p, nl, dt, energy, record, {}, {}};
  k.run();
  return k.st;
}

template <NormalLaw L, bool Single, bool Record>
ForceStats by_sub_models(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt, bool energy,
                         Vec3* record) {
  const ContactOptions& on = cp.options;
  if (on.rolling)
    return on.tangential ? run_batch<L, Single, Record, true, true>(cp, p, nl, dt, energy, record)
                         : run_batch<L, Single, Record, false, true>(cp, p, nl, dt, energy, record);
  return on.tangential ? run_batch<L, Single, Record, true, false>(cp, p, nl, dt, energy, record)
                       : run_batch<L, Single, Record, false, false>(cp, p, nl, dt, energy, record);
}

template <NormalLaw L>
ForceStats by_parts(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt, bool energy,
                    Vec3* record) {
  const bool single = cp.parts == 1;
  if (record)
    return single ? by_sub_models<L, true, true>(cp, p, nl, dt, energy, record)
                  : by_sub_models<L, false, true>(cp, p, nl, dt, energy, record);
  return single ? by_sub_models<L, true, false>(cp, p, nl, dt, energy, nullptr)
                : by_sub_models<L, false, false>(cp, p, nl, dt, energy, nullptr);
}

}  // namespace

bool batch_applies(const ContactParameters& cp, const NeighbourList& nl) {
  const ContactOptions& on = cp.options;
  return !on.twisting && !on.capillary && nl.extra_range == 0.0 && !cp.pair.empty() && !cp.bulk.empty();
}

ForceStats batch_pair_forces(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt,
                             bool energy, Vec3* record) {
  return cp.law == NormalLaw::Hertz ? by_parts<NormalLaw::Hertz>(cp, p, nl, dt, energy, record)
                                    : by_parts<NormalLaw::Linear>(cp, p, nl, dt, energy, record);
}

}  // namespace demfem
