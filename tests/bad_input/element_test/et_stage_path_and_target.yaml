# bad input: a stage that gives both a path and a stress target p (which one runs?)
# command: element-test
# exit: 2
# message: {file}:11:16: tests[0].stages[0].path: a stage is either a path or a stress target (p, q), not both: split it into two stages
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {path: triaxial_compression, axial_strain: 0.01, p: 200.0e3}
