# bad input: an element-test output block with "folder"
# command: element-test
# exit: 2
# message: {file}:10:10: output: unknown key 'folder'
# message: Allowed keys: directory
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01}
output: {folder: results/x}
