# bad input: an element test with spacing "logarithmic"
# command: element-test
# exit: 2
# message: {file}:9:64: tests[0].spacing: 'logarithmic' is not allowed
# message: expected one of: linear, log
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01, spacing: logarithmic}
