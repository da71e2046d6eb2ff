# An out-of-tree Tsuchi plugin: find the installed Tsuchi and build a law against it.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<Tsuchi's install prefix>
#   cmake --build build
#   TSUCHI_PLUGIN_PATH=build <prefix>/bin/tsuchi run slope.yaml
cmake_minimum_required(VERSION 3.22)
project(undrained_clay LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Tsuchi 0.1 REQUIRED)
tsuchi_add_plugin(undrained_clay SOURCES undrained_clay.cpp)
