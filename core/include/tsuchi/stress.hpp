#pragma once
// Stress-tensor helpers for constitutive-law plugins, on 6 Voigt components (xx, yy, zz, yz,
// xz, xy; tensor shear components; tension positive).
#include <cmath>

#include "tsuchi/types.hpp"

namespace tsuchi {

// Mean stress p = tr(sigma) / 3 (tension positive).
inline double mean_stress(const double* s) {
  return (s[XX] + s[YY] + s[ZZ]) / 3.0;
}

// J2 = s:s / 2 of the deviator of s.
inline double second_invariant(const double* s) {
  const double p = mean_stress(s);
  const double dx = s[XX] - p, dy = s[YY] - p, dz = s[ZZ] - p;
  return 0.5 * (dx * dx + dy * dy + dz * dz) + s[YZ] * s[YZ] + s[XZ] * s[XZ] + s[XY] * s[XY];
}

// Isotropic linear elastic increment: sigma += K tr(d_eps) I + 2 G dev(d_eps).
inline void add_elastic_increment(double* s, const double* d_eps, double bulk, double shear) {
  const double volumetric = d_eps[XX] + d_eps[YY] + d_eps[ZZ];
  const double iso = (bulk - 2.0 * shear / 3.0) * volumetric;
  for (int k = 0; k < 3; ++k) s[k] += iso + 2.0 * shear * d_eps[k];
  for (int k = 3; k < kVoigt; ++k) s[k] += 2.0 * shear * d_eps[k];
}

// sigma = p I + factor * dev(sigma): scale the deviator and set the mean stress.
inline void set_mean_and_scale_deviator(double* s, double p, double factor) {
  const double p_old = mean_stress(s);
  for (int k = 0; k < 3; ++k) s[k] = p + factor * (s[k] - p_old);
  for (int k = 3; k < kVoigt; ++k) s[k] *= factor;
}

}  // namespace tsuchi
