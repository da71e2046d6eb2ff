# bad input: UMAT max_substeps 0
# exit: 2
# message: {file}:7:79: materials[0].max_substeps: value 0 is out of range; max_substeps must be in [1, 1000000] (PNEWDT
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7, max_substeps: 0,
     library: ../data/no_such_umat.so}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
