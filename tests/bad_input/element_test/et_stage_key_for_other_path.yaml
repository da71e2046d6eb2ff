# bad input: an isotropic stage given axial_strain (the triaxial target; it would be ignored)
# command: element-test
# exit: 2
# message: {file}:12:39: tests[0].stages[1]: unknown key 'axial_strain'. Allowed keys: path, final_pressure, steps, spacing
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {path: isotropic_compression, final_pressure: 200.0e3}
      - {path: isotropic_compression, axial_strain: 0.01}
