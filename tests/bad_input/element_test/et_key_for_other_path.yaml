# bad input: an oedometer test given axial_strain (the triaxial key; it would be ignored)
# command: element-test
# exit: 2
# message: {file}:9:32: tests[0]: unknown key 'axial_strain'
# message: Allowed keys: initial_pressure, name, path, plane_strain, spacing, steps, vertical_strain
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - {name: a, path: oedometer, axial_strain: 0.05}
