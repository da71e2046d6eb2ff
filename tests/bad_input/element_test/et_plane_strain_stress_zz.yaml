# bad input: a plane-strain mixed test that stress-controls zz
# command: element-test
# exit: 2
# message: {file}:10:19: tests[0].plane_strain: a plane-strain point keeps the zz strain at zero: it cannot be
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    path: mixed
    plane_strain: true
    initial_stress: [-5.0e4, -5.0e4, -5.0e4, 0, 0, 0]
    control: {zz: {stress: 0}, yy: {strain: -0.02}}
