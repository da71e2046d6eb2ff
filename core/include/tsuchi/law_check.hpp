#pragma once
// The law test kit: checks any constitutive law can be put through, in C++ tests
// (check_law, and tsuchi_add_law_test in CMake) or from a file (`tsuchi law-check FILE.yaml`):
//   zero increment   stress and state unchanged (to 1e-12 of the stress)
//   objectivity      sigma_0 and d_eps rotated by R give R sigma R^T (to 1e-10; 3-D only)
//   convergence      one strain path in N, 2N and 4N increments: |s_4N - s_2N| within the
//                    declared tolerance of the stress, at the declared order or better (or
//                    equal to round-off: 1e-10)
//   random paths     random strain increments (each path drifting along a random direction of
//                    its own, with noise) from each start never give NaN, a failure, or
//                    a stress outside the law's yield surface (ConstitutiveLaw::yield_function,
//                    where it declares one; to 1e-6 of the stress)
//   wave modulus     along random unit directions n the finite-difference uniaxial-strain
//                    stiffness n.(d sigma).n / h is at most the max_wave_modulus the law set
//                    (x (1 + 1e-6)), which is finite and > 0
//   threads          a batch updated on one thread and in two halves on two threads at once
//                    agree to the bit
// Every start goes through the law's set_initial_state first.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tsuchi/law.hpp"

namespace tsuchi {

struct LawCheckOptions {
  int dimension = 3;  // 2: plane strain (no objectivity check; zz, yz, xz increments zero)
  // Starting stresses [Pa], tension positive; empty: isotropic -100 kPa, and (-80, -120, -80)
  // kPa with a shear of -10 kPa in xy.
  std::vector<std::array<double, kVoigt>> start_stresses;
  double density = 1800.0;         // [kg/m^3]
  int paths = 20;                  // random paths per start
  int increments = 50;             // increments per random path
  double strain_increment = 2e-3;  // the largest norm of a random increment
  double path_strain = 0.01;       // the convergence path's total strain (norm)
  int path_increments = 40;        // N of the convergence path (then 2N and 4N)
  double order = 1.0;              // the declared order of convergence
  double tolerance = 1e-2;         // the declared tolerance, relative to the stress
  std::uint64_t seed = 1;          // of the random increments and directions
};

struct LawCheckResult {
  std::string check;  // "zero increment", "objectivity", ...
  bool passed = false;
  std::string detail;  // what was measured
};

// Runs every check on `law`; never throws for the law's own failures (they fail a check).
std::vector<LawCheckResult> check_law(const ConstitutiveLaw& law, const LawCheckOptions& options);

}  // namespace tsuchi
