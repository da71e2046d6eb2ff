# Direct shear, Model 90x30 (width x height 90 x 30 cm), written by generate.py
# (edit the template there, not this file). Load: pressure; cone: plane_strain; softening: off;
# cell 0.02 m, 2 x 2 particles per cell. Lower half driven at 0.6 m/s for 0.5 s.
tsuchi: 1
title: direct shear Model 90x30
dimension: 2
grid:
  origin: [0, 0]
  extent: [1.3, 0.44]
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
  - {name: specimen, material: sand, particles_per_cell: 2, box: {min: [0.04, 0.05], max: [0.94, 0.35]}}
conditions:  # in both stages: the upper half, the load, the probe
  - {name: upper_left, type: rigid_wall, corner: [0.04, 0.2], edge: [0, 0.24], normal: [1, 0]}
  - {name: upper_right, type: rigid_wall, corner: [0.94, 0.2025], edge: [0, 0.2375], normal: [-1, 0], behind: front_material}
  - {name: upper_lip, type: rigid_wall, corner: [0.95, 0.2025], edge: [0.34, 0], normal: [0, -1]}
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 0.05}}
  - {name: pressure, type: traction, traction: [0, -15696], surface: y_max,
     box_min: [0.04, 0.34], box_max: [0.94, 0.35], amplitude: {half_cosine_ramp: 0.05}}
  - {name: probe, type: shear_plane, plane_y: 0.2, x_min: 0.04, x_max: 0.94}
stages:
  - name: consolidation  # the lower half held, damped, until at rest
    duration: 0.5
    min_duration: 0.1
    energy_ratio: 1.0e-4
    conditions:
      - {name: held_floor, type: rigid_wall, corner: [0, 0.05], edge: [1.28, 0], normal: [0, 1], contact: no_slip}
      - {name: held_left, type: rigid_wall, corner: [0.04, 0.05], edge: [0, 0.1475], normal: [1, 0]}
      - {name: held_right, type: rigid_wall, corner: [0.94, 0.05], edge: [0, 0.15], normal: [-1, 0]}
      - {name: held_lip, type: rigid_wall, corner: [-0.3, 0.1975], edge: [0.33, 0], normal: [0, 1]}
      - {name: damping, type: local_damping, coefficient: 0.7}
  - name: shearing  # the lower half driven, undamped
    duration: 0.5
    conditions:
      - {name: lower_floor, type: rigid_wall, corner: [0, 0.05], edge: [1.28, 0], normal: [0, 1], contact: no_slip, velocity: [{time: [0, 0.01], value: [0, 0.6]}, 0]}
      - {name: lower_left, type: rigid_wall, corner: [0.04, 0.05], edge: [0, 0.1475], normal: [1, 0], velocity: [{time: [0, 0.01], value: [0, 0.6]}, 0]}
      - {name: lower_right, type: rigid_wall, corner: [0.94, 0.05], edge: [0, 0.15], normal: [-1, 0], velocity: [{time: [0, 0.01], value: [0, 0.6]}, 0]}
      - {name: lower_lip, type: rigid_wall, corner: [-0.3, 0.1975], edge: [0.33, 0], normal: [0, 1], velocity: [{time: [0, 0.01], value: [0, 0.6]}, 0]}
time: {courant: 0.5}
output: {field_interval: 0.05, series_interval: 0.002}
