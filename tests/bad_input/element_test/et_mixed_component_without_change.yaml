# bad input: a mixed test whose yy control has neither stress nor strain
# command: element-test
# exit: 2
# message: {file}:11:36: tests[0].control.yy: give either stress or strain (the change over the test)
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    path: mixed
    initial_stress: [-5.0e4, -5.0e4, -5.0e4, 0, 0, 0]
    control: {xx: {stress: 0}, yy: {}}
