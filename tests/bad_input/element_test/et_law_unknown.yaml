# bad input: an element test of law "linear_elastik"
# command: element-test
# exit: 2
# message: {file}:7:17: unknown constitutive law 'linear_elastik'
# message: did you mean 'linear_elastic'?
tsuchi: 1
material: {law: linear_elastik, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01}
