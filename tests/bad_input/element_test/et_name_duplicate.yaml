# bad input: two element tests named "a" (the second would overwrite a.csv)
# command: element-test
# exit: 2
# message: {file}:9:12: tests[1].name: test name 'a' is used twice
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01}
  - {name: a, path: oedometer, vertical_strain: 0.02}
