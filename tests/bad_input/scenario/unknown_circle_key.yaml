# bad input: 'center' (US spelling) for 'centre' in a circle
# exit: 2
# message: {file}:10:31: bodies[0].circle: unknown key 'center'
# message: did you mean 'centre'?
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, circle: {center: [0.5, 0.5], radius: 0.2}}
time: {duration: 0.01}
