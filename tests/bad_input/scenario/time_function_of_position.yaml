# bad input: a wall velocity that depends on x
# exit: 2
# message: {file}:13:20: conditions[0].velocity[1]: character 7 of expression '0.1 * x': unknown name 'x' (known: t, pi, sin, cos, tan, exp, log, sqrt, abs); a function of time depends on t only (a time function is a number, an expression in t such as "0.002 * sin(2 * pi * 5 * t)", a table {time: [0, 1], value: [0, 1]} or a ramp {half_cosine_ramp: 0.02, value: 1})
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: rigid_wall, corner: [0, 0.1], edge: [1, 0], normal: [0, 1],
     velocity: [0, "0.1 * x"]}
