#pragma once
// FE materials (*MAT_ELASTIC, *MAT_RIGID, *MAT_VISCOELASTIC,
// *MAT_MOONEY-RIVLIN_RUBBER): what does not
// change during a run. The stress updates live with the elements that use
// them (membrane.hpp, shell_bt.hpp).
#include <cstdint>

#include "demfem/base/rules.hpp"

namespace demfem::fem {

enum class MaterialKind : int {
  Elastic = 0,       // *MAT_ELASTIC / *MAT_001: RO, E, PR
  Rigid = 20,        // *MAT_RIGID / *MAT_020: RO, E, PR, CMO, CON1, CON2
  Viscoelastic = 6,  // *MAT_VISCOELASTIC / *MAT_006: RO, BULK, G0, GI, BETA
  Rubber = 27,       // *MAT_MOONEY-RIVLIN_RUBBER / *MAT_027: RO, PR, A, B (membranes)
  // A contact surface only (LS-DYNA's *MAT_NULL shells): no stiffness and no
  // mass; E and PR serve the contact law. Its nodes are driven from outside
  // (a host code through the C API), never integrated.
  Null = 9,
};

struct Material {
  int64_t id = 0;
  MaterialKind kind = MaterialKind::Elastic;
  double density = 0.0;  // RO
  double youngs = 0.0;   // E (elastic, rigid); for viscoelastic the short-time 9 K G0 / (3 K + G0)
  double poisson = 0.0;  // PR (elastic, rigid); for viscoelastic (3 K - 2 G0) / (6 K + 2 G0)
  // *MAT_VISCOELASTIC: shear relaxation G(t) = GI + (G0 - GI) exp(-BETA t),
  // elastic bulk response.
  double bulk = 0.0;  // BULK
  double g0 = 0.0;    // G0, short-time shear modulus
  double gi = 0.0;    // GI, long-time shear modulus
  double beta = 0.0;  // BETA, decay constant [1/time]
  // *MAT_MOONEY-RIVLIN_RUBBER: W = A (I1 - 3) + B (I2 - 3), incompressible;
  // youngs = 6 (A + B) and poisson = PR (0.49 to 0.5) for the time step.
  double mooney_rivlin_a = 0.0;  // A
  double mooney_rivlin_b = 0.0;  // B
  // *MAT_RIGID constraints (global axes, CMO = 1). Codes as LS-DYNA:
  // CON1 (translation) and CON2 (rotation): 0 free, 1 x, 2 y, 3 z, 4 x and y,
  // 5 y and z, 6 z and x, 7 all three.
  int cmo = 0;
  int con1 = 0;
  int con2 = 0;

  double shear_modulus() const { return youngs / (2.0 * (1.0 + poisson)); }
  // Young's modulus and Poisson's ratio of an isotropic solid of bulk
  // modulus K and shear modulus G: E = 9 K G / (3 K + G),
  // nu = (3 K - 2 G) / (6 K + 2 G) (a viscoelastic material's short-time E, nu).
  struct Moduli {
    double youngs, poisson;
  };
  static Moduli from_bulk_shear(double bulk, double shear) {
    return {9.0 * bulk * shear / (3.0 * bulk + shear),
            (3.0 * bulk - 2.0 * shear) / (6.0 * bulk + 2.0 * shear)};
  }
  // The rules of its kind: RO positive (not for Null); elastic, rigid and
  // null: E positive, PR in (-1, 0.5); viscoelastic: BULK and G0 positive,
  // GI in [0, G0], BETA not negative; rubber: A and B not negative, A + B
  // positive, PR in [0.49, 0.5] (nearly incompressible, as LS-DYNA asks).
  FieldCheck check() const;
  // Plane-stress dilatational wave speed sqrt(E / (rho (1 - nu^2))): the
  // speed of the shell and membrane time step.
  double plate_wave_speed() const;
};

// Bits of a constrained-axis code (CON1, CON2): bit k set = axis k fixed.
unsigned axis_mask(int code);

}  // namespace demfem::fem
