#pragma once
// Isotropic elastic parameters shared by the law plugins: youngs_modulus and poisson_ratio, or
// bulk_modulus and shear_modulus.
#include <string>

#include "tsuchi/schema.hpp"

namespace tsuchi {

struct ElasticModuli {
  double bulk = 0.0;   // K [Pa]
  double shear = 0.0;  // G [Pa]
};

// Declares the four parameters, all optional; read_elastic_moduli requires one of the pairs.
void add_elastic_parameters(Schema& schema);
ElasticModuli read_elastic_moduli(const ParameterSet& params, const std::string& law);

}  // namespace tsuchi
