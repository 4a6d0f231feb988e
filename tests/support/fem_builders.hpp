#pragma once
// Meshes for FE tests, built by calls (no deck): a rectangular plate, a
// cube-sphere, a closed box.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "demfem/fem/model.hpp"

namespace demfem::test {

// Node indices of a structured grid, row-major.
struct Grid {
  int nx = 0, ny = 0;
  int32_t first = 0;
  int32_t at(int i, int j) const { return first + j * (nx + 1) + i; }
};

// A flat plate [0, lx] x [0, ly] at z = 0 of nx x ny quads in part `part`.
// Node and element ids start at first_id. Normals point to +z.
inline Grid add_plate(fem::Model& m, int32_t part, double lx, double ly, int nx, int ny, double thickness,
                      int64_t first_id = 1) {
  Grid g{nx, ny, static_cast<int32_t>(m.nodes())};
  int64_t id = first_id;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.add_node(id++, {lx * i / nx, ly * j / ny, 0.0});
  int64_t eid = first_id;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.add_shell(eid++, part, {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)}, thickness);
  return g;
}

// The quads of a cube's surface on the integer lattice [0, n]^3, each as 4
// corner points numbered with the normal pointing out of the cube (or in).
using Lattice = std::array<int, 3>;
inline std::vector<std::array<Lattice, 4>> cube_surface(int n, bool outward) {
  std::vector<std::array<Lattice, 4>> quads;
  // Face a = side: running axes b, c with (a, b, c) cyclic, so that
  // (u, v) -> (u+1, v) -> (u+1, v+1) turns about +a: outward on the far side.
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
          auto at = [&](int du, int dv) {
            Lattice p{};
            p[a] = side ? n : 0;
            p[b] = u + du;
            p[c] = v + dv;
            return p;
          };
          std::array<Lattice, 4> q = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
          if ((side == 1) != outward) std::swap(q[1], q[3]);
          quads.push_back(q);
        }
    }
  return quads;
}

// Adds the nodes of the lattice points (once each, ids from 1 up by the
// model's node count) placed by `where`, and the shells of the quads (split
// into triangles 0-1-2, 0-2-3 when asked); returns the elements' node lists.
template <class Where>
std::vector<std::array<int32_t, 4>> add_lattice_shells(fem::Model& m, int32_t part, int n,
                                                       const std::vector<std::array<Lattice, 4>>& quads,
                                                       double thickness, bool triangles, Where where) {
  std::vector<int32_t> index(static_cast<size_t>((n + 1) * (n + 1) * (n + 1)), -1);
  auto node = [&](const Lattice& p) {
    int32_t& slot = index[static_cast<size_t>((p[2] * (n + 1) + p[1]) * (n + 1) + p[0])];
    if (slot < 0) slot = m.add_node(static_cast<int64_t>(m.nodes()) + 1, where(p));
    return slot;
  };
  std::vector<std::array<int32_t, 4>> elements;
  for (const auto& lq : quads) {
    const std::array<int32_t, 4> q = {node(lq[0]), node(lq[1]), node(lq[2]), node(lq[3])};
    if (triangles) {
      elements.push_back({q[0], q[1], q[2], q[2]});
      elements.push_back({q[0], q[2], q[3], q[3]});
    } else {
      elements.push_back(q);
    }
  }
  int64_t eid = 1;
  for (const auto& e : elements) m.add_shell(eid++, part, e, thickness);
  return elements;
}

// A sphere of radius r about `centre` meshed as a cube whose faces are
// n x n quads projected onto the sphere (or 2 n^2 triangles per face).
// Segments are numbered with normals pointing INTO the sphere, so that a
// positive *LOAD_SEGMENT pressure (which acts against the normal) inflates
// it. Returns the element node lists (the pressure segments).
inline std::vector<std::array<int32_t, 4>> add_cube_sphere(fem::Model& m, int32_t part, double r, int n,
                                                           double thickness, bool triangles = false,
                                                           Vec3 centre = {}) {
  return add_lattice_shells(m, part, n, cube_surface(n, false), thickness, triangles, [&](const Lattice& p) {
    const Vec3 c{2.0 * p[0] / n - 1.0, 2.0 * p[1] / n - 1.0, 2.0 * p[2] / n - 1.0};
    return centre + (r / norm(c)) * c;
  });
}

// A closed box [0, a]^3 + origin of 6 square plates, each n x n quads,
// normals outward.
inline void add_box(fem::Model& m, int32_t part, double a, int n, double thickness, Vec3 origin = {}) {
  add_lattice_shells(m, part, n, cube_surface(n, true), thickness, false, [&](const Lattice& p) {
    return origin + Vec3{a * p[0] / n, a * p[1] / n, a * p[2] / n};
  });
}

// A pipe of radius r (to the mid-surface) along z from z0 to z0 + length:
// nt quads around, nz along, normals outward. Returns the node rings,
// ring[k][a] the node at height z0 + k length / nz and angle 2 pi a / nt.
inline std::vector<std::vector<int32_t>> add_pipe(fem::Model& m, int32_t part, double r, double length,
                                                  int nt, int nz, double thickness, double z0 = 0.0) {
  std::vector<std::vector<int32_t>> ring(static_cast<size_t>(nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int a = 0; a < nt; ++a) {
      const double phi = 2.0 * 3.14159265358979323846 * a / nt;
      ring[static_cast<size_t>(k)].push_back(m.add_node(
          static_cast<int64_t>(m.nodes()) + 1, {r * std::cos(phi), r * std::sin(phi), z0 + length * k / nz}));
    }
  int64_t eid = 1;
  for (const fem::ElementBlock& b : m.blocks) eid += static_cast<int64_t>(b.size());
  for (int k = 0; k < nz; ++k)
    for (int a = 0; a < nt; ++a) {
      const std::vector<int32_t>& lo = ring[static_cast<size_t>(k)];
      const std::vector<int32_t>& hi = ring[static_cast<size_t>(k + 1)];
      const size_t a0 = static_cast<size_t>(a), a1 = static_cast<size_t>((a + 1) % nt);
      m.add_shell(eid++, part, {lo[a0], lo[a1], hi[a1], hi[a0]}, thickness);
    }
  return ring;
}

inline fem::Material elastic(int64_t id, double density, double youngs, double poisson) {
  fem::Material mat;
  mat.id = id;
  mat.kind = fem::MaterialKind::Elastic;
  mat.density = density;
  mat.youngs = youngs;
  mat.poisson = poisson;
  return mat;
}

inline fem::Material rigid(int64_t id, double density, double youngs = 2e11, double poisson = 0.3) {
  fem::Material mat = elastic(id, density, youngs, poisson);
  mat.kind = fem::MaterialKind::Rigid;
  return mat;
}

// A rigid material held in all six components by its own constraints (CMO =
// 1, CON1 = CON2 = 7): a part of it is anchored (never moves) unless a
// prescribed motion drives it.
inline fem::Material held_rigid(int64_t id, double density, double youngs = 2e11, double poisson = 0.3) {
  fem::Material mat = rigid(id, density, youngs, poisson);
  mat.cmo = 1;
  mat.con1 = 7;
  mat.con2 = 7;
  return mat;
}

inline fem::Part part(int64_t id, int32_t material, fem::Formulation f, int nip = 2) {
  fem::Part p;
  p.id = id;
  p.material = material;
  p.formulation = f;
  p.section.nip = nip;
  return p;
}

inline Curve curve(int64_t id, std::vector<double> t, std::vector<double> y) {
  Curve c;
  c.id = id;
  c.abscissa = std::move(t);
  c.ordinate = std::move(y);
  return c;
}

}  // namespace demfem::test
