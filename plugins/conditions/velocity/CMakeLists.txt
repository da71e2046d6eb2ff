tsuchi_add_plugin(velocity SOURCES velocity.cpp)
