# bad input: an element test of mohr_coulomb with "frictionangle"
# command: element-test
# exit: 2
# message: {file}:7:109: material: constitutive law 'mohr_coulomb' has no parameter 'frictionangle'
# message: did you mean 'friction_angle'?
tsuchi: 1
material: {law: mohr_coulomb, youngs_modulus: 1.0e7, poisson_ratio: 0.3, friction_angle: 30, frictionangle: 35}
tests:
  - {name: a, path: triaxial_compression, confining_pressure: 1.0e5, axial_strain: 0.05}
