# bad input: an element-test file without tests
# command: element-test
# exit: 2
# message: {file}:5:1: element test: missing required key 'tests'
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
