# bad input: a stage of zero steps
# command: element-test
# exit: 2
# message: {file}:11:29: tests[0].stages[0].steps: must be 1 to 1e6 (one CSV row each; 1e6 steps write about 190 MB)
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {p: 200.0e3, steps: 0}
