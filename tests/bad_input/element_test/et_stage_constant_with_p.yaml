# bad input: a stress target with p, q and constant p (p and q fix the end)
# command: element-test
# exit: 2
# message: {file}:11:43: tests[0].stages[0].constant: keeps sigma_3 or p constant while q alone goes to its target: with both p and q given the end is fixed (leave constant out)
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    initial_pressure: 100.0e3
    stages:
      - {p: 200.0e3, q: 50.0e3, constant: p}
