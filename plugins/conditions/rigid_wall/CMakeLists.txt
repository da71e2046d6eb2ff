tsuchi_add_plugin(rigid_wall SOURCES rigid_wall.cpp)
tsuchi_add_plugin_test(rigid_wall SOURCES test_rigid_wall.cpp)
if(TARGET test_plugin_rigid_wall)  # the scenarios use these plugins too
  add_dependencies(test_plugin_rigid_wall tsuchi_linear tsuchi_gimp tsuchi_linear_elastic
                   tsuchi_gravity tsuchi_local_damping tsuchi_traction)
endif()
