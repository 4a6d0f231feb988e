#pragma once
// The model: everything about a run that does not change while it steps
// (MuJoCo's model/data split; the changing state lives in Particles and the
// contact lists of a Simulation).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "demfem/base/loading.hpp"
#include "demfem/base/rules.hpp"
#include "demfem/base/vec3.hpp"
#include "demfem/core/contact_model.hpp"
#include "demfem/core/material.hpp"

namespace demfem {

// *CONTROL_DISCRETE_ELEMENT (cards 1, 2) and *DEMFEM_DE_MODEL.
struct DeControl {
  double ndamp = 0.0;         // normal damping, fraction of critical (linear law)
  double tdamp = 0.0;         // tangential damping, fraction of critical (linear law)
  double fric = 0.0;          // Coulomb friction coefficient
  double fricr = 0.0;         // rolling friction coefficient
  double normk = 0.01;        // >0: scale of the bulk-modulus stiffness; <0: |NORMK| is Kn
  double sheark = 2.0 / 7.0;  // Kt / Kn (linear law)
  int cap = 0;                // 1: capillary bridges
  int mxnsc = 0;              // accepted, unused (we size lists ourselves)
  double gamma = 0.0;         // liquid surface tension
  double capvol = 0.0;        // bridge volume, fraction of 1/10 of the two sphere volumes
  double capang = 0.0;        // contact angle [degrees]
  NormalLaw law = NormalLaw::Linear;
  double cor = 1.0;    // coefficient of restitution (Hertz)
  double frict = 0.0;  // twisting friction (torque limit FRICT * a * |Fn|)
  // Initial overlaps deeper than PENTOL of the smaller radius are reported
  // at set-up: a warning (PENCHK = 0) or a refusal (PENCHK = 1).
  double pentol = 0.01;
  int penchk = 0;

  bool tangential() const { return fric > 0.0; }
  bool rolling() const { return fricr > 0.0; }
  bool twisting() const { return frict > 0.0; }
  bool capillary() const { return cap == 1 && gamma > 0.0 && capvol > 0.0; }
  bool rotations() const { return tangential() || rolling() || twisting(); }
  // NDAMP, TDAMP in [0, 1]; FRIC, FRICR, FRICT, SHEARK not negative; NORMK
  // non-zero; COR in (0, 1]; CAP 0 or 1, and with CAP = 1 GAMMA and VOL
  // positive, ANG in [0, 90) degrees; PENTOL in (0, 1], PENCHK 0 or 1.
  FieldCheck check() const;
};

// *DEMFEM_DE_PAIR: the coefficients of the contacts between the spheres of
// two parts where they differ from the global ones (as LIGGGHTS's
// peratomtypepair tables). An unset field keeps the *CONTROL_DISCRETE_ELEMENT
// / *DEMFEM_DE_MODEL value; COR acts with the Hertz law, NDAMP and TDAMP with
// the linear law.
struct DePair {
  int32_t part_i = -1, part_j = -1;  // indices into Model::parts (part_i == part_j allowed)
  std::optional<double> fric, fricr, frict, cor, ndamp, tdamp;
  // The values in the ranges of DeControl::check().
  FieldCheck check() const;
};

// *RIGIDWALL_PLANAR: an infinite plane through `point` whose normal points
// from tail to head, toward the side where the spheres are.
struct PlanarWall {
  Vec3 point;
  Vec3 normal;                 // unit
  double fric = 0.0;           // Coulomb coefficient; >= 1: no sliding (LS-DYNA's FRIC = 1)
  std::vector<int64_t> nodes;  // sorted node ids it acts on; empty: every sphere
};

// *DEMFEM_DOMAIN: the simulation box. Spheres that leave a non-periodic side
// are removed and counted. Without it the domain is unbounded.
struct Domain {
  bool bounded = false;
  Vec3 lo, hi;
  std::array<bool, 3> periodic{false, false, false};
  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  double length(int k) const { return hi[k] - lo[k]; }
};

// *DEFINE_DE_INJECTION: new spheres of a part enter through a rectangle
// (centre XC, YC, ZC; sides XL along x, YL along y; in the global axes, CID 0)
// at the mass flow rate RMASS, with radii in [RMIN, RMAX] and the velocity
// VX, VY, VZ, from TBEG to TEND.
struct Injection {
  enum class Radii : int { Uniform = 0, Gaussian = 1 };  // IFUNC
  int32_t part = -1;                                     // index into Model::parts
  int64_t node_set = 0;  // SID: the node set the new spheres belong to (0: none)
  Vec3 centre;
  double length_x = 0.0, length_y = 0.0;
  double mass_rate = 0.0;
  double r_min = 0.0, r_max = 0.0;
  Vec3 velocity;
  double t_begin = 0.0, t_end = 1e20;
  // Uniform: r uniform in [RMIN, RMAX]; Gaussian: mean (RMIN + RMAX) / 2,
  // standard deviation (RMAX - RMIN) / 6, truncated to [RMIN, RMAX].
  Radii radii = Radii::Uniform;
  uint64_t seed = 1;  // of the injection's own random stream (a demfem field)
  // XC, YC, ZC and VX, VY, VZ finite; XL, YL, RMASS, RMIN positive; RMAX not
  // below RMIN; a sphere of RMAX fits the rectangle; TEND not before TBEG.
  FieldCheck check() const;
  // The fields of card 1 (XC ... YL): the rest are on card 2.
  static bool on_card1(const std::string& field) {
    return field == "XC" || field == "YC" || field == "ZC" || field == "XL" || field == "YL";
  }
};

// *DEFINE_DE_ACTIVE_REGION of TYPE 1 (a *DEFINE_BOX, widened by the margins
// XM, YM, ZM): spheres that leave it are deleted and counted.
struct ActiveRegion {
  bool active = false;
  Vec3 lo, hi;
};

// *DEFINE_DE_BOND: parallel bonds (Potyondy & Cundall 2004) formed at the
// start between neighbouring spheres of the set whose gap is below MAXGAP.
// Each is a cylinder of cement of radius SFA min(r1, r2) between the two
// spheres that carries normal and shear force, bending and twisting moment,
// and breaks when its normal or shear stress reaches PBN_S or PBS_S.
//
// *DEFINE_DE_HBOND (law Moduli, seed 000): bonds to every sphere within
// BONDR (r1 + r2), each a normal and a shear spring whose stiffness comes
// from the bulk and shear modulus of the spheres' material, so that the
// packing as a whole has those moduli, and which breaks when the energy it
// holds reaches the share of the critical energy release rates FRGK (mode I)
// and FRGS (mode II) that the bonds crossing a unit area of crack carry.
struct BondDefinition {
  enum class Law : int {
    Parallel = 0,  // *DEFINE_DE_BOND
    Moduli = 1,    // *DEFINE_DE_HBOND
  };
  Law law = Law::Parallel;
  std::vector<int32_t> parts;  // the spheres of these parts (indices into Model::parts), or
  std::vector<int64_t> nodes;  // of these node ids (sorted); both empty: none
  // PARALLEL (both laws): the ordinary contact acts alongside the intact
  // bond (false: no contact between bonded spheres until the bond breaks).
  bool parallel = false;
  // Bonds whose centre-to-centre segment crosses one of these triangles are
  // not formed (pre-cracks; a shell set's segments, quads split in two).
  std::vector<std::array<Vec3, 3>> precrack;

  // Law::Parallel
  double pbn = 0.0;      // parallel-bond modulus E_b: normal stiffness per area E_b / (r1 + r2)
  double pbs = 0.0;      // shear / normal stiffness ratio
  double pbn_s = 0.0;    // tensile strength (0: unbreakable in tension)
  double pbs_s = 0.0;    // shear strength (0: unbreakable in shear)
  double sfa = 1.0;      // bond radius / the smaller sphere radius
  double alpha = 0.0;    // damping of the bond's motion, fraction of critical
  double bendsf = 1.0;   // weight of bending and twisting in the stresses (0: none)
  double maxgap = 1e-4;  // > 0: times min(r1, r2); < 0: |MAXGAP| absolute

  // Law::Moduli
  double pbk_sf = 1.0;  // scale on the material's bulk modulus K
  double pbs_sf = 1.0;  // scale on the material's shear modulus G
  double frgk = 0.0;    // critical energy release rate in mode I [J/m^2] (0: unbreakable)
  double frgs = 0.0;    // in mode II (0: unbreakable in shear)
  double bondr = 1.05;  // reach: bonded while the centre distance <= BONDR (r1 + r2)
  // 3: a solid; 2: a plate of thickness `thick` whose spheres lie in one
  // plane z = const (plane stress).
  int dim = 3;
  double thick = 0.0;
  // The packing's solid fraction (volume in 3D, area in 2D): each sphere
  // stands for its own volume / pack of the solid. 0: measured from the
  // set's bounding box (exact for a box-shaped specimen).
  double pack = 0.0;
};

// The DEM's part of a run (its time control, load curves and body loads
// come from the Loading and TimeControl the run gives the Simulation).
struct Model {
  std::vector<Material> materials;
  std::vector<Part> parts;
  std::vector<PlanarWall> walls;
  DeControl de;
  Domain domain;
  std::vector<Injection> injections;
  std::vector<BondDefinition> bonds;
  std::vector<DePair> pairs;  // at most one per pair of sphere parts
  ActiveRegion active_region;
  // Ids of injected spheres start here (0: after the largest sphere id), so a
  // deck can keep them above every *NODE id.
  int64_t first_injected_id = 0;
  // Verlet skin as a fraction of the smallest sphere diameter (0.1 as LAMMPS'
  // granular examples); the list is rebuilt when a sphere has moved half of it.
  double skin_fraction = 0.2;
  // Particles are re-sorted by cell for locality at the first rebuild after
  // this many steps.
  int sort_interval = 1000;

  // The coefficients of the contacts between parts a and b: the global
  // ones, with those of their *DEMFEM_DE_PAIR.
  PairCoefficients pair_coefficients(int32_t a, int32_t b) const;
  // The pairs' parts exist and no pair is named twice; returns the index
  // of the first offending pair and what is wrong, or -1.
  int32_t check_pairs(std::string& what) const;
};

}  // namespace demfem
