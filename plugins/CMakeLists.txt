add_subdirectory(shapes/linear)
add_subdirectory(laws/linear_elastic)
add_subdirectory(conditions/velocity)
add_subdirectory(conditions/gravity)
