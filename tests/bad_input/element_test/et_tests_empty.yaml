# bad input: an element-test file with an empty tests list
# command: element-test
# exit: 2
# message: {file}:7:8: element test.tests: expected a list of tests
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests: []
