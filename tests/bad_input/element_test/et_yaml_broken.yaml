# bad input: an element-test file with an unclosed flow mapping
# command: element-test
# exit: 2
# message: {file}:7:
# message: '}'
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01}
