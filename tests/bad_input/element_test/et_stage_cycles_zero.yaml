# bad input: a group of stages repeated 0 times
# command: element-test
# exit: 2
# message: {file}:12:17: tests[0].stages[1].cycles: must be 1 to 1e6
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {p: 200.0e3}
      - cycles: 0
        stages: [{q: 50.0e3}, {q: 0}]
