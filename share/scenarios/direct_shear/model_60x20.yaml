# Direct shear, Model 60x20 (width x height 60 x 20 cm), written by generate.py
# (edit the template there, not this file). Load: pressure; cone: plane_strain; softening: off;
# cell 0.02 m, 2 x 2 particles per cell. Lower half driven at 0.4 m/s for 0.5 s.
tsuchi: 1
title: direct shear Model 60x20
dimension: 2
grid:
  origin: [0, 0]
  extent: [0.9, 0.32]
  cell_size: 0.02
shape_function: {type: gimp, variant: uGIMP}
materials:
  - name: sand
    law: drucker_prager
    density: 1600
    youngs_modulus: 10000000
    poisson_ratio: 0.3
    friction_angle: 33
    dilatancy_angle: 0
    cohesion: 0
    cone: plane_strain
bodies:
  - {name: specimen, material: sand, particles_per_cell: 2, box: {min: [0.04, 0.04], max: [0.64, 0.24]}}
conditions:  # in both stages: the upper half, the load, the probe
  - {name: upper_left, type: rigid_wall, corner: [0.04, 0.14], edge: [0, 0.18], normal: [1, 0]}
  - {name: upper_right, type: rigid_wall, corner: [0.64, 0.1425], edge: [0, 0.1775], normal: [-1, 0], behind: front_material}
  - {name: upper_lip, type: rigid_wall, corner: [0.65, 0.1425], edge: [0.24, 0], normal: [0, -1]}
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 0.05}}
  - {name: pressure, type: traction, traction: [0, -15696], surface: y_max,
     box_min: [0.04, 0.23], box_max: [0.64, 0.24], amplitude: {half_cosine_ramp: 0.05}}
  - {name: probe, type: shear_plane, plane_y: 0.14, x_min: 0.04, x_max: 0.64}
stages:
  - name: consolidation  # the lower half held, damped, until at rest
    duration: 0.5
    min_duration: 0.1
    energy_ratio: 1.0e-4
    conditions:
      - {name: held_floor, type: rigid_wall, corner: [0, 0.04], edge: [0.88, 0], normal: [0, 1], contact: no_slip}
      - {name: held_left, type: rigid_wall, corner: [0.04, 0.04], edge: [0, 0.0975], normal: [1, 0]}
      - {name: held_right, type: rigid_wall, corner: [0.64, 0.04], edge: [0, 0.1], normal: [-1, 0]}
      - {name: held_lip, type: rigid_wall, corner: [-0.2, 0.1375], edge: [0.23, 0], normal: [0, 1]}
      - {name: damping, type: local_damping, coefficient: 0.7}
  - name: shearing  # the lower half driven, undamped
    duration: 0.5
    conditions:
      - {name: lower_floor, type: rigid_wall, corner: [0, 0.04], edge: [0.88, 0], normal: [0, 1], contact: no_slip, velocity: [{time: [0, 0.01], value: [0, 0.4]}, 0]}
      - {name: lower_left, type: rigid_wall, corner: [0.04, 0.04], edge: [0, 0.0975], normal: [1, 0], velocity: [{time: [0, 0.01], value: [0, 0.4]}, 0]}
      - {name: lower_right, type: rigid_wall, corner: [0.64, 0.04], edge: [0, 0.1], normal: [-1, 0], velocity: [{time: [0, 0.01], value: [0, 0.4]}, 0]}
      - {name: lower_lip, type: rigid_wall, corner: [-0.2, 0.1375], edge: [0.23, 0], normal: [0, 1], velocity: [{time: [0, 0.01], value: [0, 0.4]}, 0]}
time: {courant: 0.5}
output: {field_interval: 0.05, series_interval: 0.002}
