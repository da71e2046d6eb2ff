// An example soil law built outside the Tsuchi tree (README.md beside this file,
// docs/plugin-guide.md): undrained clay, von Mises perfect plasticity with the undrained shear
// strength s_u. Elastic predictor with K and G, then a radial return of the deviatoric stress
// to |s| = sqrt(2) s_u, so that the largest shear stress in plane-strain or simple shear is
// s_u, as for Tresca. State: the equivalent plastic strain.
#include <cmath>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

// Each parameter declared once: the schema, and the handles the constructor reads by.
struct Parameters {
  Schema schema;
  Parameter<double> shear_modulus =
      schema.real("shear_modulus", "Pa", "shear modulus G").above(0.0);
  Parameter<double> bulk_modulus =
      schema.real("bulk_modulus", "Pa", "bulk modulus K (large: nearly incompressible)").above(0.0);
  Parameter<double> strength =
      schema.real("undrained_shear_strength", "Pa", "s_u: the largest shear stress").above(0.0);
};
const Parameters& parameters() {
  static const Parameters declared;
  return declared;
}

// name, initial value, doc, unit; listed by `tsuchi plugins`
const std::vector<StateVariable> kStateVariables = {
    {"equivalent_plastic_strain", 0.0, "sqrt(2/3 e_p:e_p), accumulated", "1"}};

class UndrainedClay final : public ConstitutiveLaw {
 public:
  explicit UndrainedClay(const ParameterSet& p)
      : shear_(p[parameters().shear_modulus]),
        bulk_(p[parameters().bulk_modulus]),
        strength_(p[parameters().strength]) {}

  std::vector<StateVariable> state_variables() const override { return kStateVariables; }
  double initial_wave_modulus() const override { return bulk_ + 4.0 * shear_ / 3.0; }
  // For `tsuchi law-check`: |s| - sqrt(2) s_u, <= 0 inside [Pa].
  double yield_function(const double* s, const double* /*state*/) const override {
    const double p = (s[XX] + s[YY] + s[ZZ]) / 3.0;
    double j2 = 0.0;
    for (int k = 0; k < kVoigt; ++k)
      j2 += (k < 3 ? 0.5 : 1.0) * (s[k] - (k < 3 ? p : 0.0)) * (s[k] - (k < 3 ? p : 0.0));
    return std::sqrt(2.0 * j2) - std::sqrt(2.0) * strength_;
  }

  void update(MaterialPointBatch& b) const override {
    for (Index i = 0; i < b.count; ++i) {
      const double* de = &b.strain_increment[i * kVoigt];
      double* s = &b.stress[i * kVoigt];
      const double volumetric = de[XX] + de[YY] + de[ZZ];
      for (int k = 0; k < 3; ++k)
        s[k] += bulk_ * volumetric + 2.0 * shear_ * (de[k] - volumetric / 3.0);
      for (int k = 3; k < kVoigt; ++k) s[k] += 2.0 * shear_ * de[k];
      // deviatoric part and its norm: J2 = 1/2 s:s (shear components counted twice)
      const double p = (s[XX] + s[YY] + s[ZZ]) / 3.0;
      double dev[kVoigt];
      for (int k = 0; k < kVoigt; ++k) dev[k] = s[k] - (k < 3 ? p : 0.0);
      double j2 = 0.0;
      for (int k = 0; k < kVoigt; ++k) j2 += (k < 3 ? 0.5 : 1.0) * dev[k] * dev[k];
      const double radius = std::sqrt(2.0 * j2);        // |s|
      const double limit = std::sqrt(2.0) * strength_;  // |s| at tau = s_u in pure shear
      if (radius > limit) {
        const double scale = limit / radius;
        for (int k = 0; k < kVoigt; ++k) s[k] = (k < 3 ? p : 0.0) + scale * dev[k];
        b.state[i] += std::sqrt(2.0 / 3.0) * (radius - limit) / (2.0 * shear_);
      }
    }
    b.max_wave_modulus = initial_wave_modulus();
  }

 private:
  double shear_, bulk_, strength_;
};

}  // namespace

TSUCHI_PLUGIN("undrained_clay", registry) {
  registry.add_law<UndrainedClay>(
      "undrained_clay", "Example out-of-tree law: undrained clay, von Mises perfect plasticity",
      parameters().schema, kStateVariables);
}
