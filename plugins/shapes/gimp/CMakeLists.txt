tsuchi_add_plugin(gimp SOURCES gimp.cpp)
tsuchi_add_plugin_test(gimp SOURCES test_gimp.cpp)
