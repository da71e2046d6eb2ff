# A direct shear box (the Model 30x20 of a Japanese research report's MPM study of
# direct box shear, coarse) built from rigid walls, in two stages.
# Consolidation: gravity and a pressure of rho g x 1.0 m on the top (standing for the loading
# plate) are ramped on, with local damping, until the kinetic energy is below 1e-4 of the
# strain energy. Shearing: the lower half (floor, left and right walls, and a lip under the
# upper soil on the left) is driven at 0.2 m/s, undamped; the upper half (left and right
# walls, and a lip over the lower soil on the right) is held throughout. The floor and the
# lips are long enough for the whole 0.1 m travel. The walls of the two halves end 2.5 mm short
# of the shear plane (y = 0.14), so that no row of nodes belongs to both halves. Shear force:
# reactions.csv, the x forces of the upper walls; band stresses: the `probe` columns. The full
# study, generated for seven sizes, is share/scenarios/direct_shear/.
tsuchi: 1
title: direct shear box 30 x 20 cm from rigid walls
dimension: 2
grid:
  origin: [0, 0]
  extent: [0.6, 0.3]
  cell_size: 0.02
shape_function: {type: gimp, variant: uGIMP}
materials:
  - name: sand
    law: drucker_prager
    density: 1600
    youngs_modulus: 10.0e6
    poisson_ratio: 0.3
    friction_angle: 33
    dilatancy_angle: 0
    cohesion: 0
    cone: plane_strain
bodies:
  - {name: specimen, material: sand, particles_per_cell: 2, box: {min: [0.1, 0.04], max: [0.4, 0.24]}}
conditions:  # in both stages
  - {name: upper_left, type: rigid_wall, corner: [0.1, 0.1425], edge: [0, 0.1575], normal: [1, 0]}
  - {name: upper_right, type: rigid_wall, corner: [0.4, 0.1425], edge: [0, 0.1575], normal: [-1, 0]}
  - {name: upper_lip, type: rigid_wall, corner: [0.4, 0.1425], edge: [0.2, 0], normal: [0, -1]}
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 0.05}}
  - {name: pressure, type: traction, traction: [0, -15696], surface: y_max,
     box_min: [0.1, 0.235], box_max: [0.4, 0.24], amplitude: {half_cosine_ramp: 0.05}}
  - {name: probe, type: shear_plane, plane_y: 0.14, x_min: 0.1, x_max: 0.4}
stages:
  - name: consolidation
    duration: 0.3
    min_duration: 0.06
    energy_ratio: 1.0e-4
    conditions:  # the lower half held, and damping
      - {name: held_floor, type: rigid_wall, corner: [0.0, 0.04], edge: [0.5, 0], normal: [0, 1],
         contact: no_slip}
      - {name: held_left, type: rigid_wall, corner: [0.1, 0.04], edge: [0, 0.0975], normal: [1, 0]}
      - {name: held_right, type: rigid_wall, corner: [0.4, 0.04], edge: [0, 0.0975], normal: [-1, 0]}
      - {name: damping, type: local_damping, coefficient: 0.7}
  - name: shearing
    duration: 0.5
    conditions:  # the lower half driven: 0.2 m/s, reached 0.01 s into the stage
      - {name: lower_floor, type: rigid_wall, corner: [0.0, 0.04], edge: [0.5, 0], normal: [0, 1],
         contact: no_slip, velocity: [{time: [0, 0.01], value: [0, 0.2]}, 0]}
      - {name: lower_left, type: rigid_wall, corner: [0.1, 0.04], edge: [0, 0.0975], normal: [1, 0],
         velocity: [{time: [0, 0.01], value: [0, 0.2]}, 0]}
      - {name: lower_right, type: rigid_wall, corner: [0.4, 0.04], edge: [0, 0.0975], normal: [-1, 0],
         velocity: [{time: [0, 0.01], value: [0, 0.2]}, 0]}
      - {name: lower_lip, type: rigid_wall, corner: [0.0, 0.1375], edge: [0.1, 0], normal: [0, 1],
         velocity: [{time: [0, 0.01], value: [0, 0.2]}, 0]}
time: {courant: 0.5}
output: {field_interval: 0.05, series_interval: 0.002}
