# bad input: a stress target at p = -50 kPa (compression is positive here)
# command: element-test
# exit: 2
# message: {file}:11:13: tests[0].stages[0].p: must not be negative (compression is positive here) [Pa or 1]
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {p: -50.0e3}
