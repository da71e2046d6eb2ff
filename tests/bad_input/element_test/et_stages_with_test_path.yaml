# bad input: a test with stages that also names a path
# command: element-test
# exit: 2
# message: {file}:9:11: tests[0].path: a test with stages gives each stage its own path (or a stress target p, q): move the path into the stages
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    path: triaxial_compression
    initial_pressure: 100.0e3
    stages:
      - {path: triaxial_compression, axial_strain: 0.01}
