add_executable(cagekit-cli cli_main.cpp)
target_link_libraries(cagekit-cli PRIVATE core)
