# bad input: a geostatic stress on a UMAT body without k0 (a UMAT declares none; libm's cos stands in, never called)
# exit: 2
# message: {file}:9:79: bodies[0].initial_stress.k0: give k0: the law of material 'soil' implies no coefficient of earth
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7, library: libm.so.6, symbol: cos}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}, initial_stress: {type: geostatic, surface: 0.6}}
time: {duration: 0.01}
