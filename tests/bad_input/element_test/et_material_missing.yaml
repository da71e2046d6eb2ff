# bad input: an element-test file without a material
# command: element-test
# exit: 2
# message: {file}:5:1: element test: missing required key 'material'
tsuchi: 1
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01}
