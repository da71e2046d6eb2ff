# A rigid pile pulled out of K0 soil (issue 18's check, not yet met: docs/validation.md, "Not
# yet right"). Plane strain, elastic soil (E = 20 MPa, nu = 0.3, K0 = 0.5, geostatic start), a
# 4 cm pile embedded 0.4 m in a slot of its width, Coulomb contact mu = 0.3, held for 0.05 s,
# then pulled up at 10 mm/s from 0.1 s; local damping 0.7. The target is a shaft force of
# mu K0 sigma'_v L on each face, mu K0 gamma L^2 / 2 = 235 N/m; held, the normal force on a face
# is 766-771 N/m against K0 gamma L^2 / 2 = 785. While pulled the normal force grows (the MUSL
# re-map's contact, traced in docs/validation.md).
tsuchi: 1
title: rigid pile pulled out of K0 soil
dimension: 2
grid: {origin: [0, 0], extent: [0.6, 0.7], cell_size: 0.01}
shape_function: linear
materials:
  - {name: soil, law: linear_elastic, density: 2000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 8000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
bodies:
  - name: ground
    material: soil
    polygon: {vertices: [[0, 0], [0.6, 0], [0.6, 0.6], [0.32, 0.6], [0.32, 0.2], [0.28, 0.2], [0.28, 0.6], [0, 0.6]]}
    initial_stress: {type: geostatic, surface: 0.6, k0: 0.5}
  - name: pile
    material: steel
    box: {min: [0.28, 0.2], max: [0.32, 0.65]}
    rigid: {hold: [x, rotation], drive: {velocity_y: {time: [0, 0.05, 0.1], value: [0, 0, 0.01]}}}
contact:
  - {bodies: [pile, ground], friction: 0.3}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: left, type: velocity, face: x_min, velocity_x: 0}
  - {name: right, type: velocity, face: x_max, velocity_x: 0}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
  - {name: damping, type: local_damping, coefficient: 0.7}
time: {duration: 0.3}
output: {field_interval: 0.1, series_interval: 0.002}
