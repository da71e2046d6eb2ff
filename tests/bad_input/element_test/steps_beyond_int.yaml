# bad input: an element test of 4294967346 steps (ran 50 before: issue 17, item 4)
# command: element-test
# exit: 2
# message: {file}:9:62: tests[0].steps: is 4294967346, out of range
# message: out of range
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01, steps: 4294967346}
