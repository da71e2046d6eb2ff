# bad input: a law 'cam_clay' that is not installed
# exit: 2
# message: {file}:8:23: unknown constitutive law 'cam_clay' Registered constitutive laws: drucker_prager
# message: Registered constitutive laws: drucker_prager, linear_elastic, modified_cam_clay, mohr_coulomb, umat
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: cam_clay, density: 1800, lambda: 0.2, kappa: 0.05}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
