# bad input: a triaxial stage without its target axial_strain
# command: element-test
# exit: 2
# message: {file}:11:38: tests[0].stages[0]: unknown key 'axial_strian'; did you mean 'axial_strain'? Allowed keys: path, axial_strain, steps, spacing
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {path: triaxial_compression, axial_strian: 0.01}
