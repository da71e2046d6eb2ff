// The `linear_elastic` plugin, loaded from its .so: the stress response to uniaxial and shear
// strain increments against Hooke's law, the wave modulus, and its parameter ranges.
#include <gtest/gtest.h>

#include "support.hpp"

namespace {

using namespace tsuchi;

std::unique_ptr<ConstitutiveLaw> make(double E, double nu) {
  static Registry registry;
  if (registry.all().empty()) registry.load_directories(Registry::default_search_path());
  const PluginEntry& e = registry.find(PluginKind::law, "linear_elastic", {});
  ParameterSet p;
  p.set("youngs_modulus", E, {});
  p.set("poisson_ratio", nu, {});
  return e.make_law(p);
}

TEST(LinearElastic, HookesLaw) {
  const double E = 2.0e7, nu = 0.3;
  auto law = make(E, nu);
  const double G = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  EXPECT_NEAR(law->initial_wave_modulus(), K + 4 * G / 3, 1e-6 * E);
  // point 0: uniaxial strain; point 1: simple shear (tensor component eps_xy)
  double stress[12] = {};
  const double de[12] = {1e-4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2e-4};
  const double spin[6] = {};
  MaterialPointBatch b;
  b.count = 2;
  b.stress = stress;
  b.strain_increment = de;
  b.rotation_increment = spin;
  b.dt = 1e-3;
  law->update(b);
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
  EXPECT_NEAR(stress[XX], (lambda + 2 * G) * 1e-4, 1e-9 * E);
  EXPECT_NEAR(stress[YY], lambda * 1e-4, 1e-9 * E);
  EXPECT_NEAR(stress[ZZ], lambda * 1e-4, 1e-9 * E);
  EXPECT_NEAR(stress[6 + XY], 2 * G * 2e-4, 1e-9 * E);
  EXPECT_NEAR(stress[6 + XX], 0.0, 1e-9 * E);
  EXPECT_NEAR(b.max_wave_modulus, K + 4 * G / 3, 1e-6 * E);
}

TEST(LinearElastic, SchemaDeclaresRanges) {
  Registry registry;
  registry.load_directories(Registry::default_search_path());
  const PluginEntry& e = registry.find(PluginKind::law, "linear_elastic", {});
  const ParameterSpec* nu = e.schema.find("poisson_ratio");
  ASSERT_NE(nu, nullptr);
  EXPECT_EQ(nu->max, 0.5);
  EXPECT_FALSE(nu->max_inclusive);
  ASSERT_NE(e.schema.find("youngs_modulus"), nullptr);
  EXPECT_EQ(e.schema.find("youngs_modulus")->unit, "Pa");
}

}  // namespace
