# bad input: a q target beyond the strength of Drucker-Prager sand (the run fails, saying at which stage)
# command: element-test
# exit: 3
# message: element test 'a' of material 'material': the stress control did not converge at step 2 of stage 2 (the material cannot carry the prescribed stress?)
tsuchi: 1
material: {law: drucker_prager, youngs_modulus: 1.0e7, poisson_ratio: 0.3, friction_angle: 33, cohesion: 0, cone: compression}
tests:
  - name: a
    initial_pressure: 20.0e3
    stages:
      - {p: 40.0e3}
      - {q: 1.0e6, steps: 20}
