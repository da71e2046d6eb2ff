# bad input: a body with both a box and a circle
# exit: 2
# message: {file}:9:71: bodies[0].circle: give only one of box, circle or polygon, not both box and circle (the region to fill)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}, circle: {centre: [0.5, 0.5], radius: 0.2}}
time: {duration: 0.01}
