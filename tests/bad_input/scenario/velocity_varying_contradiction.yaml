# bad input: a velocity that varies in time on x_max and a fixed one on y_min share a corner node: refused when read, not hours into the run
# exit: 2
# message: {file}:13:5: the conditions 'shaker' and 'floor' prescribe velocity_x of the node at (1, 0) m differently (a time function and 0 m/s); make their node sets meet only where they agree (box_min, box_max), or give the node one of them
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {name: shaker, type: velocity, face: x_max, velocity_x: "0.01 * sin(2 * pi * t)"}
  - {name: floor, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
