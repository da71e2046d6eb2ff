# bad input: an element test of linear_elastic with poisson_ratio 0.6
# command: element-test
# exit: 2
# message: {file}:6:71: material.poisson_ratio: value 0.6 is out of range; poisson_ratio must be in [-0.999, 0.5)
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.6}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01}
