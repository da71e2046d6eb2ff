// A law that sets its state from the start (tests/test_law_errors.cpp, "initial state"): each
// point keeps the mean pressure, height and density it had when set_initial_state ran, and a
// point whose pressure exceeds `refuse_above` is refused. Its update is elasticity with no
// shear stiffness (the state stays as set).
#include <cmath>
#include <string>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {
using namespace tsuchi;

struct Parameters {
  Schema schema;
  Parameter<double> modulus = schema.real("wave_modulus", "Pa", "K + 4G/3").above(0.0);
  Parameter<double> refuse_above =
      schema.real("refuse_above", "Pa", "the largest mean pressure it starts from")
          .above(0.0)
          .fallback(INFINITY);
};
const Parameters& parameters() {
  static const Parameters declared;
  return declared;
}

const std::vector<StateVariable> kStateVariables = {
    {"start_pressure", -1.0, "-tr(sigma)/3 when the state was set", "Pa"},
    {"start_height", -1.0, "y when the state was set", "m"},
    {"start_density", -1.0, "density when the state was set", "kg/m^3"}};

class InitialStateLaw final : public ConstitutiveLaw {
 public:
  explicit InitialStateLaw(const ParameterSet& p)
      : modulus_(p[parameters().modulus]), refuse_above_(p[parameters().refuse_above]) {}
  std::vector<StateVariable> state_variables() const override { return kStateVariables; }
  double initial_wave_modulus() const override { return modulus_; }
  void set_initial_state(InitialStateBatch& b) const override {
    for (Index i = 0; i < b.count; ++i) {
      const double* s = &b.stress[i * kVoigt];
      const double pressure = -(s[XX] + s[YY] + s[ZZ]) / 3.0;
      double* state = &b.state[i * 3];
      state[0] = pressure;
      state[1] = b.position[i * b.dimension + 1];
      state[2] = b.density[i];
      if (pressure > refuse_above_ && b.refused < 0) {
        b.refused = i;
        b.refusal = "p = " + std::to_string(pressure) + " Pa lies outside the yield surface";
      }
    }
  }
  void update(MaterialPointBatch& b) const override {
    for (Index i = 0; i < b.count; ++i) {
      const double* de = &b.strain_increment[i * kVoigt];
      const double volumetric = de[XX] + de[YY] + de[ZZ];
      for (int k = 0; k < 3; ++k) b.stress[i * kVoigt + k] += modulus_ / 3.0 * volumetric;
    }
    b.max_wave_modulus = modulus_;
  }

 private:
  double modulus_, refuse_above_;
};
}  // namespace

TSUCHI_PLUGIN("test_initial_state", registry) {
  registry.add_law<InitialStateLaw>("test_initial_state", "a law that keeps its start",
                                    parameters().schema, kStateVariables);
}
