# bad input: an element test on path "triaxial" (not a path name)
# command: element-test
# exit: 2
# message: {file}:9:21: tests[0].path: 'triaxial' is not allowed
# message: expected one of: triaxial_compression, isotropic_compression, oedometer, simple_shear, mixed
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: triaxial, confining_pressure: 1.0e5, axial_strain: 0.05}
