# bad input: a shear_plane probe with zone_fraction 1.5
# exit: 2
# message: {file}:12:78: conditions[0].zone_fraction: value 1.5 is out of range; zone_fraction must be in (0, 1] (width
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: shear_plane, plane_y: 0.4, x_min: 0.2, x_max: 0.8, zone_fraction: 1.5}
