# Element tests of Modified Cam Clay (plugins/laws/modified_cam_clay, docs/theory.md "Modified
# Cam Clay"): a normally consolidated clay (OCR 1 on the ellipse through the start) with
# lambda = 0.2, kappa = 0.04, M = 1.2 and N = 2.8 (v on the NCL at 1 kPa). Each test starts
# from its own initial stress, where set_initial_state puts p_c (OCR 1: p_c = p0) and e (from N).
#   tsuchi element-test share/examples/modified_cam_clay/element_tests.yaml --out results/mcc
# Expected (docs/validation.md, "Modified Cam Clay"): de/d ln p = -0.2 on the NCL and -0.04 on
# the swelling line; drained q/p -> M at p = 3 p0 / (3 - M) = 166.7 kPa; undrained
# p -> 2^(-0.8) p0 = 57.4 kPa with q/p -> M. The plots (element_tests.png) have e-ln p and
# eps_v-eps_a beside the stress paths.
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
  # isotropic load, unload and reload, stress-controlled (q stays 0): the NCL from 100 kPa to
  # 1 MPa, a swelling line back to 100 kPa, then the swelling line up to 1 MPa (p_c) and the
  # NCL beyond, to 2 MPa
  - name: isotropic_load_unload_reload
    initial_pressure: 100.0e3
    steps: 100
    stages:
      - {p: 1.0e6}     # load: normally consolidated, de/d ln p = -lambda
      - {p: 100.0e3}   # unload: overconsolidated (OCR 10 at the end), de/d ln p = -kappa
      - {p: 2.0e6}     # reload: elastic to 1 MPa, then on the NCL again
  # drained triaxial compression at sigma_3 = 100 kPa; the critical state is approached
  # asymptotically (q/p 1.124 at 30 % axial strain, 1.192 at 60 %, 1.1996 at 100 %)
  - {name: drained_triaxial_100kPa, path: triaxial_compression, confining_pressure: 100.0e3, axial_strain: 1.0, steps: 1000}
  # undrained triaxial compression: constant volume (no drainage of an incompressible pore
  # fluid), the lateral strains solved so that sigma_xx = sigma_zz; effective stresses
  - {name: undrained_triaxial_100kPa, path: undrained_triaxial, confining_pressure: 100.0e3, axial_strain: 0.3, steps: 600}
