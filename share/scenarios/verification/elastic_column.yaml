# Elastic column under self-weight on a fixed base, laterally on rollers, gravity ramped over
# thirty periods of the first mode so that it comes to rest. Exact by equilibrium whatever the
# law: sigma_yy = -rho0 g (H0 - Y), Y the particle's reference height.
# rho0 g H0 / E = 0.001: H0 = 1 m, rho0 = 1000 kg/m^3, E = 9.81 MPa.
tsuchi: 1
title: elastic column, rho0 g H0 / E = 0.001, 32 cells
dimension: 2
scheme: musl
grid:
  origin: [0, 0]
  extent: [0.0625, 1.125]    # two cells wide (3-node stencils need two); 4 cells of head room
  cell_size: 0.03125         # 32 cells over the height
shape_function: linear
materials:
  - {name: soil, law: linear_elastic, density: 1000, youngs_modulus: 9.81e6, poisson_ratio: 0}
bodies:
  - {name: column, material: soil, particles_per_cell: 2, box: {min: [0, 0], max: [0.0625, 1]}}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: left, type: velocity, face: x_min, velocity_x: 0}
  - {name: right, type: velocity, face: x_max, velocity_x: 0}
  # first-mode period 4 H0 / sqrt(E / rho0) = 0.0404 s; ramp over thirty of them (the
  # residual oscillation after a ramp of ten was 1.4e-3 rho0 g H0, docs/validation.md)
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 1.212}}
time:
  duration: 1.252
  courant: 0.5
output:
  field_interval: 0.111
  series_interval: 0.001
