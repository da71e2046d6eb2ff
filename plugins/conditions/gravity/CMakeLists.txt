tsuchi_add_plugin(gravity SOURCES gravity.cpp)
