#pragma once
// Constitutive-law plugin interface. A law is called once per batch: a contiguous range of the
// particles of one material. The core has already rotated the stress by the Jaumann rate
// (sigma += (W sigma - sigma W) dt); the law adds the constitutive response to the strain
// increment and updates its state variables in place. Laws are dimension-independent: they
// always see 6 Voigt components (plane strain has zero out-of-plane strain increments).
#include <string>
#include <vector>

#include "tsuchi/types.hpp"

namespace tsuchi {

struct StateVariable {
  std::string name;
  double initial_value = 0.0;
  std::string doc;
};

struct MaterialPointBatch {
  Index count = 0;
  double* stress = nullptr;                    // 6 per point [Pa], tension positive; in/out
  const double* strain_increment = nullptr;    // 6 per point (tensor shear components)
  const double* rotation_increment = nullptr;  // 3 per point: W dt (W_yz, W_xz, W_xy)
  double* state = nullptr;                     // state_variables().size() per point; in/out
  const double* density = nullptr;             // current density [kg/m^3]
  double dt = 0.0;                             // [s]
  double cell_size = 0.0;  // grid cell size h [m] (regularised softening); 0 = no grid
  // Set by the law:
  double max_wave_modulus = 0.0;  // max over the batch of the current K + 4G/3 [Pa]
  Index failed = -1;              // first point whose update failed (e.g. no convergence)
  std::string failure;            // why (only read when failed >= 0)
};

class ConstitutiveLaw {
 public:
  virtual ~ConstitutiveLaw() = default;
  virtual std::vector<StateVariable> state_variables() const { return {}; }
  // Elastic p-wave modulus K + 4G/3 [Pa] at the start, for the first time step.
  virtual double initial_wave_modulus() const = 0;
  // Update stress and state of the batch. Must be safe to call concurrently on disjoint
  // batches (no mutable members).
  virtual void update(MaterialPointBatch& batch) const = 0;
};

}  // namespace tsuchi
