# bad input: a stress target in a plane-strain test (sigma_zz is not controlled there)
# command: element-test
# exit: 2
# message: {file}:13:13: tests[0].stages[1].q: a stress target (p, q) needs a 3-D point: a plane-strain point keeps its zz strain at zero, so sigma_zz is not controlled
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    plane_strain: true
    stages:
      - {path: triaxial_compression, axial_strain: 0.01}
      - {q: 50.0e3}
