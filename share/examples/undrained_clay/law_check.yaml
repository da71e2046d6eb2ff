# The law test kit on the example law (`tsuchi law-check law_check.yaml`, with the plugin on
# TSUCHI_PLUGIN_PATH): zero increment, objectivity, convergence, random paths against its
# yield function, the wave modulus, threads. Its starts lie inside |s| <= sqrt(2) s_u.
tsuchi: 1
material: {name: clay, law: undrained_clay, density: 1800, shear_modulus: 2.0e6,
           bulk_modulus: 2.0e7, undrained_shear_strength: 10.0e3}
law_check:
  start_stresses:
    - [-50.0e3, -50.0e3, -50.0e3, 0, 0, 0]
    - [-45.0e3, -55.0e3, -45.0e3, 0, 0, 2.0e3]
