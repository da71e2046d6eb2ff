# bad input: an element-test file with "test:" for "tests:"
# command: element-test
# exit: 2
# message: {file}:8:1: element test: unknown key 'test'
# message: did you mean 'tests'?
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
test:
  - {name: a, path: oedometer, vertical_strain: 0.01}
