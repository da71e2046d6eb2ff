# bad input: a test with an empty list of stages
# command: element-test
# exit: 2
# message: {file}:10:13: tests[0].stages: expected a list of stages, each a path with its target ({path: triaxial_compression, axial_strain: 0.05}) or a stress target ({p: 200.0e3, q: 0})
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages: []
