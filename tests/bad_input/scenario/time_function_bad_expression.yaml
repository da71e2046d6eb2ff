# bad input: an expression in t with an unknown function
# exit: 2
# message: {file}:12:34: bodies[1].rigid.drive.velocity_y: character 1 of expression 'sinh(t)': unknown name 'sinh' (known: t, pi, sin, cos, tan, exp, log, sqrt, abs) (a time function is a number, an expression in t such as "0.002 * sin(2 * pi * 5 * t)", a table {time: [0, 1], value: [0, 1]} or a ramp {half_cosine_ramp: 0.02, value: 1})
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: ground, material: soil, box: {min: [0.0, 0.0], max: [1.0, 0.2]}}
  - {name: plate, material: steel, box: {min: [0.2, 0.2], max: [0.4, 0.3]},
     rigid: {drive: {velocity_y: "sinh(t)"}}}
time: {duration: 0.01}
