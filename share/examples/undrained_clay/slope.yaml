# A vertical cut in undrained clay (s_u = 10 kPa, rho = 1800 kg/m^3): it stands while its
# height is below about 3.83 s_u / (rho g) = 2.2 m (Taylor's stability number) and fails
# above. This one is 3 m high: within 1 s its face has moved out by more than 0.3 m. Uses the
# example plugin `undrained_clay` (tests/test_out_of_tree.sh also runs a 1.5 m cut: it stands).
tsuchi: 1
title: vertical cut in undrained clay (out-of-tree law)
dimension: 2
grid: {origin: [0, 0], extent: [8, 4], cell_size: 0.25}
shape_function: {type: gimp, variant: uGIMP}
materials:
  - {name: clay, law: undrained_clay, density: 1800, shear_modulus: 2.0e6, bulk_modulus: 2.0e7,
     undrained_shear_strength: 10.0e3}
bodies:
  - {name: cut, material: clay, particles_per_cell: 2, box: {min: [0, 0], max: [3, 3]}}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: symmetry, type: velocity, face: x_min, velocity_x: 0}
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 0.1}}
time: {duration: 1.0, courant: 0.5}
output: {field_interval: 0.25, series_interval: 0.01}
