# bad input: a q target at constant sigma_1 (not one of sigma_3, p)
# command: element-test
# exit: 2
# message: {file}:11:31: tests[0].stages[0].constant: 'sigma_1' is not allowed; expected one of: sigma_3, p (did you mean 'sigma_3'?)
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {q: 50.0e3, constant: sigma_1}
