#pragma once
// Small helpers to build models and spheres in tests without a deck.
#include <cmath>
#include <numbers>

#include "demfem/core/model.hpp"
#include "demfem/core/particles.hpp"

namespace demfem::test {

// A model with one elastic material and one part (index 0).
inline Model one_material(double density, double youngs, double poisson) {
  Model m;
  m.materials.push_back({1, density, youngs, poisson});
  Part p;
  p.id = 1;
  p.material = 0;
  m.parts.push_back(p);
  return m;
}

// A fixed time step (DTINIT), for Simulation(model, spheres, loading, time).
inline TimeControl fixed_step(double dt) {
  TimeControl t;
  t.dtinit = dt;
  return t;
}

// Constant gravity g toward -z (a *LOAD_BODY_Z of SF = g).
inline Loading gravity(double g) {
  Loading l;
  l.body_loads.push_back({2, -1, g});
  return l;
}

inline double sphere_mass(double r, double density) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r * density;
}

// Adds a solid sphere of part 0 with mass from the density of material 0.
inline void add_sphere(Particles& p, const Model& m, int64_t id, double r, const Vec3& x, const Vec3& v = {},
                       const Vec3& w = {}) {
  const double mass = sphere_mass(r, m.materials[0].density);
  p.add(id, 0, r, mass, 0.4 * mass * r * r, x, v, w);
}

}  // namespace demfem::test
