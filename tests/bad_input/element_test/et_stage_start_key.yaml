# bad input: a triaxial stage given confining_pressure (a stage goes on from where the previous ended)
# command: element-test
# exit: 2
# message: {file}:11:58: tests[0].stages[0].confining_pressure: a stage goes on from where the previous one ended: the start of a test with stages is the test's initial_pressure or initial_stress
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {path: triaxial_compression, confining_pressure: 50.0e3, axial_strain: 0.01}
