# bad input: an element test with "stepz"
# command: element-test
# exit: 2
# message: {file}:9:55: tests[0]: unknown key 'stepz'
# message: did you mean 'steps'?
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01, stepz: 100}
