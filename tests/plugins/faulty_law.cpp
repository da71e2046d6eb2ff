// A law that goes wrong on purpose (tests/test_law_errors.cpp): linear elasticity that, from
// step `from_step` on, at the particle `at_particle` (its index among all particles), throws,
// returns a NaN stress, fails (batch.failed) or leaves max_wave_modulus at 0; or whose
// initial wave modulus is 0; or whose max_wave_modulus is half its stiffness. Its stiffness acts
// on the normal components only (no shear): it is not objective. Kept out of the plugin directory
// (a scenario names it in plugin_path).
#include <cmath>
#include <stdexcept>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {
using namespace tsuchi;

class FaultyLaw final : public ConstitutiveLaw {
 public:
  explicit FaultyLaw(const ParameterSet& p)
      : modulus_(p.real("wave_modulus")),
        fault_(p.string("fault")),
        from_step_(p.integer("from_step")),
        at_particle_(p.integer("at_particle")) {}
  double initial_wave_modulus() const override {
    return fault_ == "zero_initial_modulus" ? 0.0 : modulus_;
  }
  void update(MaterialPointBatch& b) const override {
    for (Index i = 0; i < b.count; ++i) {
      for (int k = 0; k < 3; ++k)
        b.stress[i * kVoigt + k] += modulus_ * b.strain_increment[i * kVoigt + k];
      if (b.step < from_step_ || b.first_point + i != at_particle_) continue;
      if (fault_ == "throw") throw std::runtime_error("the return mapping diverged");
      if (fault_ == "nan_stress") b.stress[i * kVoigt + YY] = NAN;
      if (fault_ == "fail") {
        b.failed = i;
        b.failure = "no convergence in 50 iterations";
        return;
      }
    }
    const bool hit = b.step >= from_step_ && at_particle_ >= b.first_point &&
                     at_particle_ < b.first_point + b.count;
    b.max_wave_modulus = fault_ == "zero_modulus" && hit   ? 0.0
                         : fault_ == "understated_modulus" ? 0.5 * modulus_
                                                           : modulus_;
  }

 private:
  double modulus_;
  std::string fault_;
  long from_step_, at_particle_;
};
}  // namespace

TSUCHI_PLUGIN("test_faulty_law", registry) {
  Schema s;
  s.real("wave_modulus", "Pa", "the law's stiffness, K + 4G/3 (no shear)").above(0.0);
  s.string("fault", "what goes wrong")
      .one_of({"throw", "nan_stress", "fail", "zero_modulus", "zero_initial_modulus",
               "understated_modulus"});
  s.integer("from_step", "the first step it goes wrong at").at_least(0).fallback(0L);
  s.integer("at_particle", "the particle it goes wrong at").at_least(0).fallback(0L);
  registry.add_law<FaultyLaw>("test_faulty_law", "a law that goes wrong on purpose", s);
}
