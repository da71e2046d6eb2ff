# bad input: a test with stages and no start (initial_pressure or initial_stress)
# command: element-test
# exit: 2
# message: {file}:8:5: tests[0]: a test with stages starts from initial_pressure (isotropic, compression positive [Pa]) or from initial_stress ([xx, yy, zz, yz, xz, xy], tension positive [Pa]): give one of them
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    stages:
      - {path: triaxial_compression, axial_strain: 0.01}
