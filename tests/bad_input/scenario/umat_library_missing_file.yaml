# bad input: a UMAT whose library file does not exist
# exit: 2
# message: {file}:10:15: parameter 'library' of material 'soil'
# message: the library cannot be loaded:
# message: no_such_umat.so does not exist
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7, props: [1.0e7, 0.3],
     library: ../data/no_such_umat.so}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
