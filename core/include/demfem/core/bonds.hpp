#pragma once
// Bonds between spheres, two laws in one set of arrays:
//
// Parallel bonds (Potyondy & Cundall 2004, seed 003; LS-DYNA's
// *DEFINE_DE_BOND): a cylinder of cement of radius R = SFA min(r1, r2)
// between two spheres, of area A = pi R^2, second moment I = pi R^4 / 4 and
// polar moment J = pi R^4 / 2, with normal stiffness per area kn = E_b /
// (r1 + r2) and shear stiffness per area ks = PBS kn. It carries
//   normal force   Fn = kn A (d - d0)            (total: d0 the length at formation)
//   shear force    dFs = -ks A dUs               (incremental, turned with the bond)
//   twisting       dMn = -ks J dtheta_n
//   bending        dMs = -kn I dtheta_s
// and breaks for good when sigma = Fn / A + BENDSF |Ms| R / I reaches PBN_S
// or tau = |Fs| / A + BENDSF |Mn| R / J reaches PBS_S; the energy its springs
// held is then released.
//
// Moduli bonds (*DEFINE_DE_HBOND, seed 000): a normal and a shear spring
// (no moments) to every sphere within BONDR (r1 + r2). Under a uniform
// strain every bond stretches with it, and the packing's stiffness is the
// sum of its bonds' (Voigt): with S = sum of l^2 over the bonds / volume,
//   3D:  K = S kn / 9,                 G = S (2 kn + 3 ks) / 30
//   2D (plane stress):  lambda' = S (kn - ks) / 8,  G = S (kn + ks) / 8
// which the bonds invert for kn and ks from the material's K and G. S is
// taken per sphere (its bonds' half of l^2 over its volume / PACK) and
// averaged over the bond's two spheres, so that a sphere on a free surface,
// with fewer bonds, has stiffer ones. The bonds crossing a unit area of a
// plane number C = sum of l |cos| / volume (1/2 of sum l / V in 3D, 2/pi
// in 2D); a bond breaks when its energy in tension over FRGK / C plus its
// energy in shear over FRGS / C reaches 1, so that a crack costs the
// critical energy release rate per area whatever the sphere size.
//
// While a bond holds, its two spheres have no contact (the neighbour list
// leaves the pair out) unless PARALLEL says so; once it breaks, the
// ordinary contact takes over.
//
// Bonds are kept by the ids of their spheres and find their local indices
// again after every rebuild (a re-sort or a removal). The per-bond arrays
// are walked in order each step; nothing is allocated there.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"

namespace demfem {

struct BondStats {
  int64_t intact = 0;
  int64_t broken = 0;            // since the start
  double released_energy = 0.0;  // held by the bonds when they broke, since the start
  double elastic_energy = 0.0;   // held by the intact bonds (from the last energy step)
};

class Bonds {
 public:
  // Forms the bonds of every definition between spheres within MAXGAP (or
  // BONDR) of each other (a search of its own, whatever the Verlet skin). Throws
  // demfem::Error (InvalidInput) naming the definition on bad values.
  void form(const Model& model, const Particles& p);

  size_t size() const { return id_a_.size(); }
  bool empty() const { return id_a_.empty(); }

  // The (smaller id, larger id) pairs of the intact bonds without PARALLEL,
  // sorted: the pairs the neighbour list leaves out.
  const std::vector<std::pair<int64_t, int64_t>>& intact_pairs() const { return intact_pairs_; }
  // True when a bond broke since the last call to remap (the neighbour list
  // must take the pair in).
  bool changed() const { return changed_; }

  // After the spheres were reordered or removed: the local indices from the
  // ids; a bond that lost a sphere is dropped (counted neither broken nor intact).
  void remap(const Particles& p);

  // Adds the bonds' forces and moments to p.f and p.t, from the motion over
  // the last drift (x at t, v and w at t - dt/2). Breaks bonds past their
  // strength. With `energy`, also sums the intact bonds' elastic energy.
  void add_forces(Particles& p, double dt, bool energy);

  // The largest step at which the stiffest bond is resolved (before TSSFAC).
  double stable_time_step(const Particles& p) const;

  const BondStats& stats() const { return stats_; }

  // The bonds' run state (base/state_archive.hpp); the constants are formed
  // again from the model at the start. After a read, restored() rebuilds
  // what follows from it.
  template <class A>
  void archive(A& a) {
    a("a", a_);
    a("b", b_);
    a("fn", fn_);
    a("mn", mn_);
    a("fs", fs_);
    a("ms", ms_);
    a("broken", broken_);
    a("sigma", sigma_);
    a("tau", tau_);
    a("changed", changed_);
    a("stats/intact", stats_.intact);
    a("stats/broken", stats_.broken);
    a("stats/released_energy", stats_.released_energy);
    a("stats/elastic_energy", stats_.elastic_energy);
  }
  void restored() { rebuild_intact_pairs(); }

  // Per bond, for output: the spheres' local indices and ids, 0 while
  // intact (1 broken, 2 gone with a sphere), the normal and shear stress
  // (sigma, tau above; a moduli bond's forces over pi min(r1, r2)^2) of the
  // last step.
  const std::vector<uint32_t>& a() const { return a_; }  // local indices (max: the sphere is gone)
  const std::vector<uint32_t>& b() const { return b_; }
  const std::vector<int64_t>& id_a() const { return id_a_; }
  const std::vector<int64_t>& id_b() const { return id_b_; }
  const std::vector<uint8_t>& broken() const { return broken_; }
  const std::vector<double>& sigma() const { return sigma_; }
  // [bonds] the normal and shear springs' stiffness [N/m] and the length at formation.
  const std::vector<double>& normal_stiffness() const { return kn_; }
  const std::vector<double>& shear_stiffness() const { return ks_; }
  const std::vector<double>& length() const { return d0_; }
  const std::vector<double>& tau() const { return tau_; }
  // The springs' force on sphere b of bond k at the last step (n: the unit
  // vector from a to b now); the ALPHA dashpot's share is not kept.
  Vec3 spring_force_on_b(size_t k, const Vec3& n) const { return -fn_[k] * n + fs_[k]; }

 private:
  void rebuild_intact_pairs();
  double held_energy(size_t k) const;
  void add_bond(const BondDefinition& def, const Particles& p, uint32_t i, uint32_t j);
  void add_moduli_bonds(const BondDefinition& def, const Model& model, const Particles& p,
                        const std::vector<uint32_t>& members,
                        const std::vector<std::pair<uint32_t, uint32_t>>& pairs, const std::string& what);

  // [bonds] ids (id_a < id_b) and local indices of the two spheres.
  std::vector<int64_t> id_a_, id_b_;
  std::vector<uint32_t> a_, b_;
  // [bonds] constants: stiffness of the normal and shear springs [N/m], of
  // bending and twisting [N m/rad]; the section's area and the weights that
  // turn the moments into stresses (BENDSF R / I, BENDSF R / J); the length
  // at formation; the strengths; 1 / the critical energies in tension and
  // shear (0: none); damping.
  std::vector<double> kn_, ks_, kb_, kt_, area_, bend_n_, bend_s_, d0_;
  std::vector<double> strength_n_, strength_s_, inv_energy_n_, inv_energy_s_, alpha_;
  std::vector<uint8_t> moduli_;    // [bonds] 1: a moduli bond (its own time step bound)
  std::vector<uint8_t> parallel_;  // [bonds] 1: contact acts alongside
  // [bonds] state: the forces and moments on sphere b (a gets the opposite),
  // whether broken, the last stresses.
  std::vector<double> fn_, mn_;
  std::vector<Vec3> fs_, ms_;
  std::vector<uint8_t> broken_;
  std::vector<double> sigma_, tau_;
  std::vector<std::pair<int64_t, int64_t>> intact_pairs_;
  bool changed_ = false;
  BondStats stats_;
};

}  // namespace demfem
