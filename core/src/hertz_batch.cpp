// The sphere-sphere kernel of the common flowing case: Hertz-Mindlin with
// history, sliding friction or none, no rolling, twisting or cohesion (a
// hopper, a silo, a chute, a triaxial specimen). The general kernel of
// forces.cpp follows one contact from its partner's position to its force
// before the next: a chain of two square roots, a division and a third
// root that the processor waits out contact by contact. Here the list is
// scanned first for the pairs in contact, gathered into a batch, and the
// batch goes through the law stage by stage (geometry, normal, tangential,
// forces) in loops whose iterations do not depend on each other, so the
// roots and divisions of many contacts are in flight at once. The forces
// are then added in the list's order, as the general kernel adds them: the
// same pairs, the same law, the same sums.
//
// Nothing is allocated: the batch lives on the stack.
#include <algorithm>
#include <cmath>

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
};

template <bool Single, bool Record, bool Tangential>
struct HertzBatch {
  const ContactParameters& cp;
  Particles& p;
  NeighbourList& nl;
  double dt;
  bool want_energy;
  Vec3* __restrict record;
  ForceStats st;
  Batch b;
  // The owner whose force sum is open (the general kernel adds an owner's
  // forces up in its row and puts them on it at the row's end).
  uint32_t open = 0;
  Vec3 fi{}, ti{};

  const ContactModel& model(uint32_t i, uint32_t j) const {
    return Single ? cp.pair[0]
                  : cp.pair[static_cast<size_t>(p.part[i]) * static_cast<size_t>(cp.parts) + p.part[j]];
  }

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
    bool periodic = false;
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
        // touching one keeps it.
        const bool hit = r2 < rsum * rsum;
        // Separated: the contact's history is forgotten (rare: a branch
        // that guesses right).
        if (touching[k] & !hit) {
          touching[k] = 0;
          shear[k] = {};
        }
        if constexpr (Record) record[k] = {};  // a contact's force replaces it (apply)
        const int q = b.size;
        b.k[q] = k;
        b.i[q] = static_cast<uint32_t>(i);
        b.j[q] = j;
        b.dx[q] = d.x;
        b.dy[q] = d.y;
        b.dz[q] = d.z;
        b.r2[q] = r2;
        b.size += hit;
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
    normal(m);
    if constexpr (Tangential) tangential(m);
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
      b.excess[q] = overlap - kDeepOverlap * b.rmin[q];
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
  void normal(int m) {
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
    for (int q = 0; q < m; ++q) shear[b.k[q]] = {b.sx[q], b.sy[q], b.sz[q]};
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
      const Vec3 nrm{b.nx[q], b.ny[q], b.nz[q]};
      touching[k] = 1;
      ++st.contacts;
      Vec3 force = b.fn[q] * nrm;
      if constexpr (Tangential) {
        const Vec3 ft{b.dx[q], b.dy[q], b.dz[q]};
        force += ft;
        const double lever_i = b.lever_i[q], lever_j = b.lever_j[q];
        const Vec3 arm = cross(nrm, ft);  // torque per unit lever, with a minus sign
        ti -= lever_i * arm;
        t[j] -= lever_j * arm;
        if (want_energy) st.elastic_energy += 0.5 * b.kt[q] * norm2(shear[k]);
      }
      fi += force;
      f[j] -= force;
      if constexpr (Record) record[k] = force;
      if (want_energy) st.elastic_energy += law::HertzNormal{b.kn[q], 0.0}.energy(b.overlap[q]);
    }
  }
};

template <bool Single, bool Record, bool Tangential>
ForceStats run_batch(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt, bool energy,
                     Vec3* record) {
  HertzBatch<Single, Record, Tangential> k{cp, p, nl, dt, energy, record, {}, {}};
  k.run();
  return k.st;
}

template <bool Single, bool Record>
ForceStats by_tangential(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt, bool energy,
                         Vec3* record) {
  return cp.options.tangential ? run_batch<Single, Record, true>(cp, p, nl, dt, energy, record)
                               : run_batch<Single, Record, false>(cp, p, nl, dt, energy, record);
}

}  // namespace

bool hertz_batch_applies(const ContactParameters& cp, const NeighbourList& nl) {
  const ContactOptions& on = cp.options;
  return cp.law == NormalLaw::Hertz && !on.rolling && !on.twisting && !on.capillary &&
         nl.extra_range == 0.0 && !cp.pair.empty();
}

ForceStats hertz_batch_forces(const ContactParameters& cp, Particles& p, NeighbourList& nl, double dt,
                              bool energy, Vec3* record) {
  const bool single = cp.parts == 1;
  if (record)
    return single ? by_tangential<true, true>(cp, p, nl, dt, energy, record)
                  : by_tangential<false, true>(cp, p, nl, dt, energy, record);
  return single ? by_tangential<true, false>(cp, p, nl, dt, energy, nullptr)
                : by_tangential<false, false>(cp, p, nl, dt, energy, nullptr);
}

}  // namespace demfem
