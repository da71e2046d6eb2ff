# The triaxial compression tests of a Japanese research report's section on the MPM simulation
# of direct box shear (the report's figures 2.2.1-7 and 2.2.1-8): Drucker-Prager
# sand, phi = 33 deg, c = 0, drained triaxial compression at confining pressures of 10, 20 and
# 30 kPa, axial strain to 10 % on a logarithmic spacing (the figure's axis runs 0.001-0.1).
# The scan gives no stiffness: E = 10 MPa, nu = 0.3 are defaults for a medium sand at these
# stresses. Dilatancy psi = 0. The compression cone is the triaxial calibration the report uses.
#   build/bin/tsuchi element-test share/element_tests/report_triaxial.yaml
#   /usr/bin/python3 share/plots/report_triaxial.py results/report_triaxial
tsuchi: 1
title: report triaxial compression, Drucker-Prager phi = 33 deg
material:
  law: drucker_prager
  youngs_modulus: 10.0e6
  poisson_ratio: 0.3
  friction_angle: 33
  dilatancy_angle: 0
  cohesion: 0
  cone: compression
tests:
  - {name: triaxial_10kPa, path: triaxial_compression, confining_pressure: 10.0e3, axial_strain: 0.1, steps: 400, spacing: log}
  - {name: triaxial_20kPa, path: triaxial_compression, confining_pressure: 20.0e3, axial_strain: 0.1, steps: 400, spacing: log}
  - {name: triaxial_30kPa, path: triaxial_compression, confining_pressure: 30.0e3, axial_strain: 0.1, steps: 400, spacing: log}
output:
  directory: results/report_triaxial
