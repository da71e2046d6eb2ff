# bad input: an oedometer test with vertical_strain -0.01 (compression is positive here)
# command: element-test
# exit: 2
# message: {file}:8:49: tests[0].vertical_strain: must not be negative (compression is positive here) [Pa or 1]
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: -0.01}
