# bad input: three million state variables a point (check built their list of names before the memory check; review of issue 17)
# exit: 2
# message: {file}:9:43: materials[0].state_variables: value 3000000 is out of range
# message: must be in [0, 10000]
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7, props: [1.0e7, 0.3],
     library: libm.so.6, state_variables: 3000000}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
