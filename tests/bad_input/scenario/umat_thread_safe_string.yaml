# bad input: UMAT thread_safe "maybe"
# exit: 2
# message: {file}:7:78: materials[0].thread_safe: expected true or false, got 'maybe'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7, thread_safe: maybe,
     library: ../data/no_such_umat.so}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
