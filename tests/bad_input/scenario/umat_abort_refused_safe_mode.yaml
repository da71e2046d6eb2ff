# bad input: a UMAT naming libc's abort as its subroutine, checked with --no-scenario-plugins
# command: check --no-scenario-plugins
# exit: 2
# message: {file}:9:26: materials[0]: constitutive law 'umat' would load and run the library
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: umat, density: 1800, wave_modulus: 1.0e7,
     props: [], library: libc.so.6, symbol: abort}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
