#pragma once
// For a law's own GoogleTest (tsuchi_add_law_test in CMake): the law from its material block,
// as a scenario reads it, and the law test kit's checks as expectations.
//   #include "tsuchi/law_test.hpp"
//   TEST(MyLaw, PassesTheLawKit) {
//     tsuchi::Registry registry;
//     auto law = tsuchi::law_from_yaml("{law: my_law, youngs_modulus: 1.0e7}", registry);
//     tsuchi::expect_passes_law_kit(*law);
//   }
#include <gtest/gtest.h>

#include "tsuchi/element_test.hpp"
#include "tsuchi/law_check.hpp"

namespace tsuchi {

// Every check of the kit (tsuchi/law_check.hpp) on `law`, each an EXPECT with what it measured.
inline void expect_passes_law_kit(const ConstitutiveLaw& law, const LawCheckOptions& options = {}) {
  const std::vector<LawCheckResult> results = check_law(law, options);
  EXPECT_GT(results.size(), 1u) << (results.empty() ? "" : results[0].detail);
  for (const LawCheckResult& r : results) EXPECT_TRUE(r.passed) << r.check << ": " << r.detail;
}

}  // namespace tsuchi
