# core: the cage generation method as plain functions of plain data. No OpenGL, GLFW or ImGui.
add_library(core STATIC
  mesh.cpp
  icosphere.cpp
  mesh_io.cpp
  mesh_topology.cpp
  oriented_box.cpp
  voxel_grid.cpp
  voxelize.cpp
  decompose.cpp
  partial_cages.cpp
  cage_union.cpp        # CGAL (Epeck, corefinement, Nef)
  cage_checks.cpp       # CGAL (AABB tree, Side_of_triangle_mesh, self-intersections)
  model_clearance.cpp   # CGAL (AABB tree, exact predicates)
  refine.cpp
  shape_similarity.cpp
  evaluate.cpp
  auto_voxel_size.cpp
  generate_cage.cpp
  mean_value_coordinates.cpp
  cage_deformer.cpp
  report_json.cpp
)
target_include_directories(core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(core PUBLIC Eigen3::Eigen OpenMeshCore OpenMeshTools PRIVATE CGAL::CGAL)
target_compile_definitions(core PUBLIC _USE_MATH_DEFINES)
if(OpenMP_CXX_FOUND)
  target_link_libraries(core PUBLIC OpenMP::OpenMP_CXX)
endif()
