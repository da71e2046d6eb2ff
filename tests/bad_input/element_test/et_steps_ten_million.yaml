# bad input: an element test of 1e7 steps (took 5.3 GB and 7 min and wrote a 1.9 GB CSV: issue 17, item 3)
# command: element-test
# exit: 2
# message: {file}:9:62: tests[0].steps: must be 1 to 1e6
# message: 190 MB
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01, steps: 10000000}
