#pragma once
// The running state of one *DEFINE_DE_INJECTION: its random stream, the
// mass it has put in, and when it places spheres next. Spheres are placed in
// events, four per the time a sphere takes to clear its diameter (at the
// injection velocity, or falling under gravity); an event places the
// spheres the mass rate owes so far (to within half a sphere), at random
// points of the rectangle where they overlap nothing, and what cannot be
// placed is owed to the next event. The random stream is the injection's own
// (splitmix64, seeded by SEED), so a run is reproducible bit for bit.
#include <cstdint>
#include <vector>

#include "demfem/base/state_archive.hpp"
#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"

namespace demfem {

// splitmix64: small, fast and the same on every platform (the standard
// library's distributions are not).
class RandomStream {
 public:
  explicit RandomStream(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  template <class A>                                                          // base/state_archive.hpp
  void archive(A& a) {
    a("state", state_);
  }
  double normal();  // mean 0, deviation 1

 private:
  uint64_t state_;
};

class Injector {
 public:
  // Throws demfem::Error (InvalidInput) naming the injection (1-based) when
  // its values cannot work: a rectangle narrower than a sphere, RMIN > RMAX,
  // spheres that would never leave the plane.
  // `loading`: the run's body loads (the gravity of TBEG paces the events).
  Injector(const Model& model, size_t index, const Loading& loading);

  // Places the spheres owed at time t, appended to p with the injection
  // velocity (the caller turns it into its leapfrog value) and ids from
  // next_id on. Returns how many. Allocates only in its events.
  size_t inject(const Model& model, double t, double dt, Particles& p, int64_t& next_id);

  double injected_mass() const { return mass_; }
  int64_t injected() const { return count_; }
  // The spheres the rate asked for but the rectangle had no room for, so far.
  int64_t failed_placements() const { return failed_; }
  // The time between two events.
  double interval() const { return interval_; }

  // The injection's run state (base/state_archive.hpp): its random stream
  // where it stands, the next event, the radius drawn ahead, the totals.
  template <class A>
  void archive(A& a) {
    auto r = prefixed(a, "random/");
    rng_.archive(r);
    a("next_event", next_event_);
    a("next_r", next_r_);
    a("mass", mass_);
    a("count", count_);
    a("failed", failed_);
  }

 private:
  double draw_radius();
  double sphere_mass(double r) const;

  size_t index_;
  RandomStream rng_;
  double density_ = 0.0;
  Injection::Radii radii_ = Injection::Radii::Uniform;
  double r_lo_ = 0.0, r_hi_ = 0.0;
  double interval_ = 0.0;
  double next_event_ = 0.0;
  double next_r_ = 0.0;  // drawn ahead, so the mass owed is compared with a real sphere
  double mass_ = 0.0;
  int64_t count_ = 0, failed_ = 0;
  std::vector<uint32_t> near_;  // scratch: spheres near the rectangle
  std::vector<Vec3> placed_x_;  // scratch: this event's spheres
  std::vector<double> placed_r_;
};

}  // namespace demfem
