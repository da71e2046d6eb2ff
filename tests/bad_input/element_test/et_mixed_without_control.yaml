# bad input: a mixed test without its control block
# command: element-test
# exit: 2
# message: {file}:8:5: tests[0]: missing required key 'control'
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: mixed, initial_stress: [-5.0e4, -5.0e4, -5.0e4, 0, 0, 0]}
