# bad input: a mixed test whose initial_stress has 3 of its 6 components
# command: element-test
# exit: 2
# message: {file}:8:44: tests[0].initial_stress: expected 6 numbers, got 3
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: mixed, initial_stress: [-5.0e4, -5.0e4, -5.0e4], control: {yy: {strain: -0.02}}}
