# bad input: courant 1.5 (the range is (0, 1])
# exit: 2
# message: {file}:10:33: time.courant: value 1.5 is out of range; courant must be in (0, 1] (C in dt = C h / max_p(c_p + |v_p|), c_p = sqrt((K + 4G/3) / rho_p); default 0.5)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01, courant: 1.5}
