tsuchi_add_plugin(bspline SOURCES bspline.cpp)
tsuchi_add_plugin_test(bspline SOURCES test_bspline.cpp)
