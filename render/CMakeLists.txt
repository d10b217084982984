# render: OpenGL buffers, programs and the per-layer drawing of what core/ returns.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glm REQUIRED)

# Shaders are built into the binary: shaders/*.glsl -> one generated .cpp of raw string literals.
set(CAGEKIT_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
file(GLOB CAGEKIT_SHADERS CONFIGURE_DEPENDS ${CAGEKIT_SHADER_DIR}/*.glsl)
set(CAGEKIT_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${CAGEKIT_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CAGEKIT_SHADER_DIR} -DOUT=${CAGEKIT_EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${CAGEKIT_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/*.glsl")

add_library(render STATIC
  gl_program.cpp
  gpu_batches.cpp
  renderer.cpp
  orbit_camera.cpp
  layer_data.cpp
  ${CAGEKIT_EMBEDDED_SHADERS})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(render PUBLIC core PkgConfig::EPOXY glm::glm)
