# bad input: a rigid body's moment turns a rotation its drive sets
# exit: 2
# message: {file}:12:22: bodies[1].rigid.moment: acts on the free degrees of freedom only, and rotation is driven by rigid.drive: give 0 there
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: ground, material: soil, box: {min: [0.0, 0.0], max: [1.0, 0.2]}}
  - {name: plate, material: steel, box: {min: [0.2, 0.2], max: [0.4, 0.3]},
     rigid: {moment: 5, drive: {rotation: {time: [0, 1], value: [0, 0.1]}}}}
time: {duration: 0.01}
