# Generator of the default model (assets/creature.off is its committed output).
add_executable(make_creature make_creature.cpp)
target_link_libraries(make_creature PRIVATE core)
