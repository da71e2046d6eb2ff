tsuchi_add_plugin(traction SOURCES traction.cpp)
