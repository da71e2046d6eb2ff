# An elastic block on a held floor, pressed from the top by a 3-D rigid wall (a rectangle)
# moving down at 0.01 m/s, 0.02 s: the walls' outlines in bodies.xdmf (tests/test_readers.sh).
tsuchi: 1
dimension: 3
grid: {origin: [0, 0, 0], extent: [0.4, 0.4, 0.4], cell_size: 0.05}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 2.0e6, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0.1, 0.05, 0.1], max: [0.3, 0.25, 0.3]}}
conditions:
  - {name: floor, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0, velocity_z: 0}
  - {name: press, type: rigid_wall, corner: [0.05, 0.25, 0.05], edge: [0.3, 0, 0],
     edge_2: [0, 0, 0.3], normal: [0, -1, 0], velocity: [0, -0.01, 0]}
time: {duration: 0.02, courant: 0.5}
output: {field_interval: 0.005, series_interval: 0.001}
