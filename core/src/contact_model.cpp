#include "demfem/core/contact_model.hpp"

namespace demfem {

ContactModel make_contact_model(const PairCoefficients& c, double normk, double sheark, double y_eff,
                                double g_eff, double sfp) {
  ContactModel m;
  // Multiplying by an SFP of 1 is exact: without SFP the model is the
  // unscaled law to the bit.
  m.normk = normk * sfp;
  m.hertz = law::hertz_constants(y_eff, g_eff, c.beta);
  m.hertz.kn_coef *= sfp;
  m.hertz.gn_coef *= std::sqrt(sfp);
  m.linear = law::linear_dashpots(c.ndamp, c.tdamp, sheark);
  m.mu = c.fric;
  m.mu_r = c.fricr;
  m.frict = c.frict;
  return m;
}

}  // namespace demfem
