tsuchi_add_plugin(shear_plane SOURCES shear_plane.cpp)
