# bad input: a circle of radius -0.2
# exit: 2
# message: {file}:9:59: bodies[0].circle.radius: value -0.2 is out of range; radius [m] must be in (0, inf) (the radius)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, circle: {centre: [0.5, 0.5], radius: -0.2}}
time: {duration: 0.01}
