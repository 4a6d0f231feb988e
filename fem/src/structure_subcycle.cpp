// *CONTROL_SUBCYCLE: the membranes' internal forces, and the segment
// pressures on their nodes, computed once per interval of n steps at the
// positions predicted half an interval ahead, and held over the interval
// (model.hpp, Subcycle, says why the prediction: it keeps the update from
// feeding energy into the membrane).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "demfem/fem/segment_pressure.hpp"
#include "demfem/fem/structure.hpp"

namespace demfem::fem {

void Structure::mark_held_pressures() {
  subcycled_ = model_.subcycle.ratio > 1 && !membranes_.empty();
  if (!subcycled_) return;
  std::vector<uint8_t> on_membrane(x_.size(), 0);
  for (const MembraneBlock& b : membranes_)
    for (const std::array<int32_t, 4>& nd : b.elements().node)
      for (int32_t a : nd) on_membrane[static_cast<size_t>(a)] = 1;
  held_pressure_.assign(model_.pressures.size(), 0);
  for (size_t k = 0; k < model_.pressures.size(); ++k) {
    const SegmentPressure& s = model_.pressures[k];
    held_pressure_[k] =
        on_membrane[static_cast<size_t>(s.node[0])] && on_membrane[static_cast<size_t>(s.node[1])] &&
        on_membrane[static_cast<size_t>(s.node[2])] && on_membrane[static_cast<size_t>(s.node[3])];
  }
  fint_held_.assign(x_.size(), {});
  fext_held_.assign(x_.size(), {});
  x_ahead_.assign(x_.size(), {});
}

int64_t Structure::choose_substeps() const {
  // The membranes' own stable step at their current shape, as it would set
  // the run's step if they were alone.
  double own = std::numeric_limits<double>::infinity();
  for (const MembraneBlock& b : membranes_) own = std::min(own, b.stable_time_step(x_.data()));
  own *= tssfac_;
  // At dt = 0 (the forces at the start) nothing moves: one step, so the
  // first step with the run's dt starts an interval of its own.
  int64_t n = 1;
  while (dt_ > 0.0 && 2 * n <= model_.subcycle.ratio && 2.0 * static_cast<double>(n) * dt_ <= own) n *= 2;
  return n;
}

Status Structure::update_held_forces() {
  // The time the membranes' rate laws advance over: since the last update.
  const double elapsed = static_cast<double>(steps_ - last_update_) * dt_;
  substeps_ = choose_substeps();
  // Positions half an interval ahead (velocities at t - dt/2 once started).
  const double ahead = 0.5 * static_cast<double>(substeps_) * dt_;
  for (size_t i = 0; i < x_.size(); ++i) x_ahead_[i] = x_[i] + ahead * v_[i];
  std::fill(fint_held_.begin(), fint_held_.end(), Vec3{});
  std::fill(fext_held_.begin(), fext_held_.end(), Vec3{});
  const double t = time_ + ahead;
  for (size_t k = 0; k < model_.pressures.size(); ++k) {
    const SegmentPressure& s = model_.pressures[k];
    if (!held_pressure_[k] || t < s.arrival) continue;
    const double p = s.scale * loading_.curve_value(s.curve, t - s.arrival, 1.0);
    const bool tri = s.node[2] == s.node[3];
    Vec3 f[4];
    add_segment_pressure(x_ahead_[static_cast<size_t>(s.node[0])], x_ahead_[static_cast<size_t>(s.node[1])],
                         x_ahead_[static_cast<size_t>(s.node[2])], x_ahead_[static_cast<size_t>(s.node[3])],
                         tri, p, f);
    for (int a = 0; a < (tri ? 3 : 4); ++a)
      fext_held_[static_cast<size_t>(s.node[static_cast<size_t>(a)])] += f[a];
  }
  ForceTotals totals;
  ElementFailure failure;
  for (MembraneBlock& b : membranes_)
    if (!b.add_forces(x_ahead_.data(), v_.data(), elapsed, fint_held_.data(), totals, failure))
      return fail(Status::InvertedElement, failure.message);
  folded_points_ = totals.folded_points;
  most_folded_points_ = std::max(most_folded_points_, folded_points_);
  last_update_ = steps_;
  next_update_ = steps_ + substeps_;
  return Status::Ok;
}

}  // namespace demfem::fem
