# bad input: UMAT initial_state of 3 values for 2 state variables (libm.so.6 and its cos stand in for a UMAT: refused before any call)
# exit: 2
# message: {file}:8:21: parameter 'initial_state' of material 'soil' (UMAT libm.so.6): needs one value per state
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7, state_variables: 2,
     initial_state: [0, 0, 0], library: libm.so.6, symbol: cos}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
