# bad input: a UMAT library that names a directory
# exit: 2
# message: {file}:9:15: parameter 'library' of material 'soil'
# message: is a directory, not a library
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7, props: [1.0e7, 0.3],
     library: ../data}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
