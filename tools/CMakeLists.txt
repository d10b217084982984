# Generator of the default model (assets/creature.off is its committed output).
add_executable(make_creature make_creature.cpp)
target_link_libraries(make_creature PRIVATE core)

# Robustness sweep over the real models (issue 5): `cagekit-sweep`, ctest label "sweep".
add_executable(cagekit-sweep sweep.cpp)
target_link_libraries(cagekit-sweep PRIVATE core)
target_compile_definitions(cagekit-sweep PRIVATE CAGEKIT_DATA_DIR="${CAGEKIT_DATA_DIR}")

# Readings of Algorithm 1's f over voxel sizes (docs/method.md, auto size measurements).
add_executable(f_readings f_readings.cpp)
target_link_libraries(f_readings PRIVATE core)
add_executable(f_search f_search.cpp)
target_link_libraries(f_search PRIVATE core)
