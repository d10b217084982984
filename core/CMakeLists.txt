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
  narrow_part_boxes.cpp
  partial_cages.cpp
  cage_union.cpp        # CGAL (Epeck, corefinement, Nef)
  cage_checks.cpp       # CGAL (AABB tree, Side_of_triangle_mesh, self-intersections)
  model_clearance.cpp   # CGAL (AABB tree, exact predicates)
  convex_hull_cage.cpp  # CGAL (convex_hull_3)
  refine.cpp
  linear_program.cpp
  tighten_cage.cpp
  wrap_model.cpp        # CGAL (alpha_wrap_3)
  shape_similarity.cpp
  evaluate.cpp
  auto_voxel_size.cpp
  generate_cage.cpp
  mean_value_coordinates.cpp
  cage_deformer.cpp
  mvc_kernel.cpp
  mvc_kernel_avx2.cpp
  mvc_kernel_generic.cpp
  report_json.cpp
)
target_include_directories(core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(core PUBLIC Eigen3::Eigen OpenMeshCore OpenMeshTools PRIVATE CGAL::CGAL)
target_compile_definitions(core PUBLIC _USE_MATH_DEFINES)
if(OpenMP_CXX_FOUND)
  target_link_libraries(core PUBLIC OpenMP::OpenMP_CXX)
endif()

# The MVC kernel is vectorised over cage faces with glibc's vector math, which GCC uses only under
# -ffast-math (the kernel is written for it). Built for AVX2+FMA and for plain x86-64, chosen at
# run time.
set(CAGEKIT_KERNEL_FLAGS -O3 -ffast-math -fopenmp-simd)
set_source_files_properties(mvc_kernel_generic.cpp PROPERTIES COMPILE_OPTIONS "${CAGEKIT_KERNEL_FLAGS}")
set_source_files_properties(mvc_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "${CAGEKIT_KERNEL_FLAGS};-mavx2;-mfma")
