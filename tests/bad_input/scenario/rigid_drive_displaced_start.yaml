# bad input: a rigid body's displacement that is not 0 at t = 0
# exit: 2
# message: {file}:12:38: bodies[1].rigid.drive.displacement_y: the displacement at t = 0 must be 0: the body starts where its region is
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: ground, material: soil, box: {min: [0.0, 0.0], max: [1.0, 0.2]}}
  - {name: plate, material: steel, box: {min: [0.2, 0.2], max: [0.4, 0.3]},
     rigid: {drive: {displacement_y: "0.01 + 0.02 * t"}}}
time: {duration: 0.01}
