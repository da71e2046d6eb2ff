# bad input: 1000 cycles of 2000 steps (2e6 CSV rows, beyond the limit of 1e6)
# command: element-test
# exit: 2
# message: {file}:10:13: tests[0].cycles: 1000 cycles of 2000 steps add up to more than 1e6 steps in the test (one CSV row each)
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    cycles: 1000
    steps: 1000
    stages: [{q: 50.0e3}, {q: 0}]
