#pragma once
// 3- and 4-node membranes (*SECTION_SHELL ELFORM 5 or 9): in-plane stress
// only, no bending, large strain and rotation (total Lagrangian: Green-Lagrange
// strain from the deformation of the reference element, second
// Piola-Kirchhoff stress, plane stress through the thickness). Triangles: one
// integration point; quads: 2 x 2 Gauss points (full integration, no
// hourglass control), each in the tangent plane of the reference surface (a
// warped reference quad starts strain free). Materials (plane_stress.hpp):
// *MAT_ELASTIC (St. Venant-Kirchhoff), *MAT_VISCOELASTIC (elastic bulk,
// shear relaxing from G0 to GI with BETA) and *MAT_MOONEY-RIVLIN_RUBBER
// (incompressible rubber: latex).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "demfem/base/state_archive.hpp"
#include "demfem/base/vec3.hpp"
#include "demfem/fem/element_block.hpp"
#include "demfem/fem/material.hpp"
#include "demfem/fem/plane_stress.hpp"

namespace demfem::fem {

class MembraneBlock {
 public:
  // Checks the elements and precomputes their reference geometry from the
  // initial node positions x0 (indexed by node index). Throws demfem::Error
  // (InvalidInput) naming the element on zero or negative thickness, zero
  // area, a non-positive modulus, a material it cannot use.
  MembraneBlock(ElementBlock elements, const Material& material, const Vec3* x0);

  // Adds each element's mass rho t A0 to its nodes, equal shares (3 for a triangle).
  void lump_mass(double* mass) const;
  // The largest stable step of the current geometry: min over elements of
  // L / c, L the characteristic length (2 A / longest side for a triangle,
  // A / longest side for a quad, as LS-DYNA's ISDO = 0), c the plate wave
  // speed. No safety factor.
  double stable_time_step(const Vec3* x) const;
  // Adds the internal forces of the elements at positions x (time t + dt) to
  // f; v are the velocities at t + dt/2 (for the power in totals:
  // internal_power += sum f . v of the forces added). Each call advances the
  // viscoelastic history by dt (dt = 0: an instantaneous, short-time
  // response). A folded element (a point turned against the element's
  // normal, as a fabric folds) goes on. Returns false, with `failure` set, on
  // an element with an integration point whose area has collapsed
  // (det C <= 1e-12), or with a result that is not finite; then f is partly
  // updated and the run must stop. Never throws; allocates only for the
  // failure message.
  bool add_forces(const Vec3* x, const Vec3* v, double dt, Vec3* f, ForceTotals& totals,
                  ElementFailure& failure);

  // Mean over the element's integration points of the Cauchy stress
  // F S F^T / J, J = sqrt(det C) sqrt(1 + 2 E33), and of the Green-Lagrange
  // strain (with E33 along the reference normal), in global axes: xx, yy, zz,
  // xy, yz, zx. Viscoelastic: S and E33 of the last add_forces (x should be
  // its positions).
  void element_output(size_t k, const Vec3* x, double stress[6], double strain[6]) const;

  const ElementBlock& elements() const { return e_; }
  size_t size() const { return e_.size(); }

  // The block's run state (base/state_archive.hpp): the viscoelastic
  // history and the stresses last output; the geometry is the model's.
  template <class A>
  void archive(A& a) {
    archive_member(a, "visco_q", hist_, &ViscoelasticPoint::q);
    archive_member(a, "visco_e", hist_, &ViscoelasticPoint::e);
    a("s_last", s_last_);
  }

 private:
  ElementBlock e_;
  Material mat_;
  // Implementation state. Triangles (one integration point) and quads (2 x 2
  // Gauss points) are walked in two loops, each in block order. Integration
  // point ("point") j: triangle slot s is point s, quad slot s has points
  // tri_.size() + 4 s + g.
  double wave_speed_ = 0.0;           // plate wave speed of the (short-time) moduli
  ElasticPlaneStress elastic_;        // MaterialKind::Elastic
  ViscoelasticPlaneStress visco_;     // MaterialKind::Viscoelastic
  RubberPlaneStress rubber_;          // MaterialKind::Rubber
  std::vector<uint32_t> tri_, quad_;  // element indices of the triangles, of the quads
  std::vector<uint32_t> slot_;        // [m] position of element k in tri_ or quad_
  std::vector<double> area0_;         // [m] reference area A0
  // Per triangle 7 values: dN_a/dX1 (a = 0..2), dN_a/dX2, then t0 A0. Per
  // quad and Gauss point 9 values: dN_a/dX1 (a = 0..3), dN_a/dX2, then
  // t0 w det(j). X1, X2: the point's reference tangent frame (axis1_ projected
  // on the tangent plane, normal x axis1).
  std::vector<double> tri_geo_, quad_geo_;
  std::vector<Vec3> axis1_;              // [m] reference in-plane axis 1 of the element
  std::vector<Vec3> normal0_;            // [points] reference unit normal
  std::vector<ViscoelasticPoint> hist_;  // [points] viscoelastic history (empty if elastic)
  std::vector<double> s_last_;           // [3 points] viscoelastic S of the last step, for output

  // Cauchy stress, Green-Lagrange strain (with E33 along the normal) and the
  // second Piola-Kirchhoff stress of point g of element k, global axes, order
  // as element_output.
  void point_output(size_t k, int g, const Vec3* x, double stress[6], double strain[6], double pk2[6]) const;
  friend struct MembraneBlockTestAccess;  // tests/fem/membrane_test.cpp: per-point values
};

}  // namespace demfem::fem
