#include "demfem/core/injector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "demfem/base/status.hpp"

namespace demfem {

double RandomStream::normal() {
  // Box-Muller; 1 - u keeps the logarithm finite.
  const double u = 1.0 - uniform(), v = uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

Injector::Injector(const Model& model, size_t index, const Loading& loading)
    : index_(index), rng_(model.injections[index].seed) {
  const Injection& in = model.injections[index];
  const std::string what = "*DEFINE_DE_INJECTION " + std::to_string(index + 1) + ": ";
  auto invalid = [&](const std::string& msg) { throw Error(Status::InvalidInput, what + msg); };
  if (in.part < 0 || in.part >= static_cast<int32_t>(model.parts.size())) invalid("PID is not a sphere part");
  if (FieldCheck e = in.check())
    invalid((e->field == "RMIN" || e->field == "RMAX" ? "the radii must satisfy 0 < RMIN <= RMAX: " : "") +
            e->field + " " + e->rule);
  const Part& part = model.parts[static_cast<size_t>(in.part)];
  density_ = model.materials[static_cast<size_t>(part.material)].density;
  // Events four times per the time the spheres need to clear their own
  // diameter (at the injection speed, or falling under the gravity of TBEG):
  // the mass put in then lags the rate by a quarter of that at most, and a
  // new sphere finds the room the last ones left.
  const double d = 2.0 * in.r_max, v = norm(in.velocity), g = norm(loading.body_acceleration(in.t_begin));
  double clear = 0.0;
  if (g > 0.0)
    clear = (-v + std::sqrt(v * v + 2.0 * g * d)) / g;
  else if (v > 0.0)
    clear = d / v;
  else
    invalid("the spheres would never leave the rectangle: give a velocity VX, VY, VZ or a gravity");
  interval_ = 0.25 * clear;
  radii_ = in.radii;
  r_lo_ = in.r_min;
  r_hi_ = in.r_max;
  next_event_ = in.t_begin;
  next_r_ = draw_radius();
}

double Injector::sphere_mass(double r) const { return demfem::sphere_mass(r, density_); }

double Injector::draw_radius() {
  // The model is fixed for the run: its injection is read through the index
  // only in inject(); the radii bounds are kept from the constructor.
  if (radii_ == Injection::Radii::Uniform) return r_lo_ + (r_hi_ - r_lo_) * rng_.uniform();
  if (r_hi_ == r_lo_) return r_lo_;
  const double mean = 0.5 * (r_lo_ + r_hi_), sd = (r_hi_ - r_lo_) / 6.0;
  for (;;) {  // truncated by rejection: 99.7 % of draws are kept
    const double r = mean + sd * rng_.normal();
    if (r >= r_lo_ && r <= r_hi_) return r;
  }
}

size_t Injector::inject(const Model& model, double t, double dt, Particles& p, int64_t& next_id) {
  const Injection& in = model.injections[index_];
  // One event past TEND still pays what the rate owed up to TEND.
  if (t < next_event_ - 1e-9 * dt || t < in.t_begin || t > in.t_end + interval_ + dt) return 0;
  next_event_ = t + interval_;
  const double owed_total = in.mass_rate * (std::min(t, in.t_end) - in.t_begin);
  // A sphere goes in once the rate owes half of it: the mass put in then
  // stays within half a sphere of what was owed at each event.
  if (0.5 * sphere_mass(next_r_) > owed_total - mass_) return 0;
  const double hx = 0.5 * in.length_x, hy = 0.5 * in.length_y;
  // The spheres already near the rectangle, which a new one may touch.
  near_.clear();
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3 d = p.x[i] - in.centre;
    const double reach = in.r_max + p.radius[i];
    if (std::abs(d.z) < reach && std::abs(d.x) < hx + reach && std::abs(d.y) < hy + reach)
      near_.push_back(static_cast<uint32_t>(i));
  }
  placed_x_.clear();
  placed_r_.clear();
  size_t added = 0;
  constexpr int kTrials = 64;
  while (0.5 * sphere_mass(next_r_) <= owed_total - mass_) {
    const double r = next_r_;
    bool free = false;
    Vec3 x;
    for (int trial = 0; trial < kTrials && !free; ++trial) {
      x = in.centre +
          Vec3{(2.0 * rng_.uniform() - 1.0) * (hx - r), (2.0 * rng_.uniform() - 1.0) * (hy - r), 0.0};
      free = true;
      for (uint32_t i : near_) {
        const double s = r + p.radius[i];
        if (norm2(x - p.x[i]) < s * s) {
          free = false;
          break;
        }
      }
      for (size_t k = 0; k < placed_x_.size() && free; ++k) {
        const double s = r + placed_r_[k];
        free = norm2(x - placed_x_[k]) >= s * s;
      }
    }
    if (!free) {  // no room now: the mass stays owed to the next event
      ++failed_;
      break;
    }
    const double m = sphere_mass(r);
    p.add(next_id++, in.part, r, m, 0.0, x, in.velocity);
    placed_x_.push_back(x);
    placed_r_.push_back(r);
    mass_ += m;
    ++count_;
    ++added;
    next_r_ = draw_radius();
  }
  return added;
}

}  // namespace demfem
