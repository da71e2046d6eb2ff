# bad input: an element test of a UMAT whose library does not exist
# command: element-test
# exit: 2
# message: {file}:7:32: parameter 'library' of material 'material'
# message: no_such_umat.so: cannot open shared object file
tsuchi: 1
material: {law: umat, library: ../data/no_such_umat.so, props: [1.0e7, 0.3], wave_modulus: 1.0e7}
tests:
  - {name: a, path: oedometer, vertical_strain: 0.01}
