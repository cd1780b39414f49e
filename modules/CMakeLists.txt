add_subdirectory(fat-grafting)
add_subdirectory(physics-scenarios)
add_subdirectory(compare)
