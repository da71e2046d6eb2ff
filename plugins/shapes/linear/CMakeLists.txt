tsuchi_add_plugin(linear SOURCES linear.cpp)
tsuchi_add_plugin_test(linear SOURCES test_linear.cpp)
