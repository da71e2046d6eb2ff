# bad input: an element test named "../escape" (a path out of the output folder)
# command: element-test
# exit: 2
# message: {file}:8:12: tests[0].name: use letters, digits, '_', '-' and '.' only (it names the CSV file)
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: ../escape, path: oedometer, vertical_strain: 0.01}
