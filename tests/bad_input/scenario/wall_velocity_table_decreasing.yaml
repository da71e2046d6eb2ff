# bad input: a wall velocity table whose times decrease
# exit: 2
# message: {file}:13:27: conditions[0].velocity[1].time: must increase strictly [s]
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: rigid_wall, corner: [0, 0.1], edge: [1, 0], normal: [0, 1],
     velocity: [0, {time: [0, 0.02, 0.01], value: [0, 0.1, 0.1]}]}
