# bad input: a stage velocity condition contradicting a top-level one on the same nodes
# exit: 2
# message: {file}:16:18: the conditions 'floor' and 'lifter' prescribe velocity_y
# message: differently (0 and 0.1 m/s)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
conditions:
  - {name: floor, type: velocity, face: y_min, velocity_y: 0}
stages:
  - name: lift
    duration: 0.01
    conditions: [{name: lifter, type: velocity, face: y_min, velocity_y: 0.1}]
