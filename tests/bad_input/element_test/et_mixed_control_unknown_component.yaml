# bad input: a mixed test controlling component "zx" (the names are xx yy zz yz xz xy)
# command: element-test
# exit: 2
# message: {file}:12:15: tests[0].control: unknown key 'zx'
# message: Allowed keys: xx, yy, zz, yz, xz, xy
tsuchi: 1
material: {law: linear_elastic, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
tests:
  - name: a
    path: mixed
    initial_stress: [-5.0e4, -5.0e4, -5.0e4, 0, 0, 0]
    control: {zx: {strain: 0.01}}
