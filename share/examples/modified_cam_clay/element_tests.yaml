# Element tests of Modified Cam Clay (plugins/laws/modified_cam_clay, docs/theory.md "Modified
# Cam Clay"): a normally consolidated clay (OCR 1 on the ellipse through the start) with
# lambda = 0.2, kappa = 0.04, M = 1.2 and N = 2.8 (v on the NCL at 1 kPa). Each test starts
# from its own initial stress, where set_initial_state puts p_c (OCR 1: p_c = p0) and e (from N).
#   tsuchi element-test share/examples/modified_cam_clay/element_tests.yaml --out results/mcc
# Expected (docs/validation.md, "Modified Cam Clay"): de/d ln p = -0.2 on the NCL and -0.04 on
# the swelling line; drained q/p -> M at p = 3 p0 / (3 - M) = 166.7 kPa; undrained
# p -> 2^(-0.8) p0 = 57.4 kPa with q/p -> M.
tsuchi: 1
title: Modified Cam Clay element tests
material:
  name: clay
  law: modified_cam_clay
  lambda: 0.2
  kappa: 0.04
  M: 1.2
  poisson_ratio: 0.3
  N: 2.8
  OCR: 1
  density: 1800
tests:
  # the NCL: 100 kPa -> 1 MPa, stress-controlled, log-spaced
  - {name: isotropic_ncl, path: isotropic_compression, initial_pressure: 100.0e3, final_pressure: 1.0e6, steps: 100}
  # a swelling line: normally consolidated at 1 MPa (p_c = 1 MPa), unloaded to 100 kPa
  - {name: isotropic_unloading, path: isotropic_compression, initial_pressure: 1.0e6, final_pressure: 100.0e3, steps: 100}
  # drained triaxial compression at sigma_3 = 100 kPa; the critical state is approached
  # asymptotically (q/p 1.124 at 30 % axial strain, 1.192 at 60 %, 1.1996 at 100 %)
  - {name: drained_triaxial_100kPa, path: triaxial_compression, confining_pressure: 100.0e3, axial_strain: 1.0, steps: 1000}
  # undrained triaxial compression: constant volume, eps_xx = eps_zz = -eps_yy / 2
  - name: undrained_triaxial_100kPa
    path: mixed
    initial_stress: [-100.0e3, -100.0e3, -100.0e3, 0, 0, 0]
    control:
      xx: {strain: 0.15}
      yy: {strain: -0.3}
      zz: {strain: 0.15}
    steps: 600
