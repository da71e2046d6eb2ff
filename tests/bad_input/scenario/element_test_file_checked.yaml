# bad input: an element-test file given to check or run
# exit: 2
# message: {file}:6:11: scenario.material: this is an element-test file (a material and its tests), not a scenario: run `tsuchi element-test FILE`
tsuchi: 1
title: element tests
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: squeeze, path: oedometer, vertical_strain: 0.01}
