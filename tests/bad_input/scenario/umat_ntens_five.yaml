# bad input: UMAT ntens 5 (only 4 or 6 exist) (libm.so.6 and its cos stand in for a UMAT: refused before any call)
# exit: 2
# message: {file}:7:72: parameter 'ntens' of material 'soil' (UMAT libm.so.6): must be 4 (plane strain: 11, 22, 33, 12)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7, ntens: 5,
     library: libm.so.6, symbol: cos}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
