cmake_minimum_required(VERSION 3.20)
project(cagekit LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CAGEKIT_BUILD_EDITOR "Build the OpenGL editor (needs GLFW, Dear ImGui, epoxy)" ON)
option(CAGEKIT_BUILD_TESTS "Build the GoogleTest tests" ON)
option(CAGEKIT_FUZZ "Build the libFuzzer target with address and undefined-behaviour sanitizers (clang)" OFF)
if(CAGEKIT_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(TinyGLTF REQUIRED)        # glTF export of animations (libtinygltf-dev)
find_package(nlohmann_json 3 REQUIRED)  # the animation file (nlohmann-json3-dev)
find_package(OpenMP)

# Real test models: Debian's libcgal-demo ships them as an archive; unpack once into the build tree.
set(CAGEKIT_CGAL_DATA_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz)
set(CAGEKIT_DATA_DIR ${CMAKE_BINARY_DIR}/cgal-data/data/meshes)
if(EXISTS ${CAGEKIT_CGAL_DATA_ARCHIVE} AND NOT EXISTS ${CAGEKIT_DATA_DIR}/cow.off)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/cgal-data)
  file(ARCHIVE_EXTRACT INPUT ${CAGEKIT_CGAL_DATA_ARCHIVE} DESTINATION ${CMAKE_BINARY_DIR}/cgal-data)
endif()

add_subdirectory(core)
if(CAGEKIT_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(tools)
add_subdirectory(python)   # the Python module cagekit (pybind11; skipped without it), its tests
add_subdirectory(blender)  # the Blender add-on's zip, its headless test

if(CAGEKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
