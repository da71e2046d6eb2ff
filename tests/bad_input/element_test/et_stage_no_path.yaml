# bad input: a stage with neither a path nor a stress target
# command: element-test
# exit: 2
# message: {file}:11:9: tests[0].stages[0]: give the stage a path (triaxial_compression, isotropic_compression, oedometer, simple_shear, mixed, undrained_triaxial) or a stress target (p and/or q [Pa])
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {steps: 10}
