# bad input: an element test of 0 steps
# command: element-test
# exit: 2
# message: {file}:8:62: tests[0].steps: must be 1 to 1e6
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01, steps: 0}
