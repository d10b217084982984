# core: the cage generation method as plain functions of plain data. No OpenGL, GLFW or ImGui.
add_library(core STATIC
  # mesh/: types, files, topology, the exact checks
  mesh/mesh.cpp
  mesh/icosphere.cpp
  mesh/mesh_io.cpp             # load_mesh (one read, then a reader per format) and save_mesh
  mesh/mesh_reading.cpp        # what the readers share: lines of tokens, numbers, checks
  mesh/read_off.cpp
  mesh/read_obj.cpp
  mesh/read_ply.cpp
  mesh/read_stl.cpp
  mesh/mesh_topology.cpp
  mesh/subdivide.cpp
  mesh/symmetry_plane.cpp      # CGAL (AABB tree): the model's mirror plane, if any
  mesh/far_pieces.cpp          # pieces far from the rest (stray triangles, outliers)
  mesh/unit_scale.cpp          # coordinates by a power of two near their size (exact)
  mesh/cage_checks.cpp         # CGAL (AABB tree, Side_of_triangle_mesh, self-intersections)
  mesh/model_clearance.cpp     # CGAL (AABB tree, exact predicates)
  # generate/: the method, voxels to refined cage, then tightening
  generate/oriented_box.cpp
  generate/voxel_grid.cpp
  generate/voxelize.cpp
  generate/decompose.cpp
  generate/narrow_part_boxes.cpp
  generate/partial_cages.cpp
  generate/cage_union.cpp      # CGAL (Epeck, corefinement, Nef)
  generate/convex_hull_cage.cpp  # CGAL (convex_hull_3)
  generate/refine.cpp
  generate/linear_program.cpp
  generate/wrap_model.cpp      # CGAL (alpha_wrap_3)
  generate/tighten_cage.cpp
  generate/auto_voxel_size.cpp
  generate/symmetric_cage.cpp   # CGAL (clip): a cage cut at a plane, one half mirrored
  generate/generate_cage.cpp
  # edit/: edits of a cage as a mesh, with vertex maps; mirror partners
  edit/cage_edit.cpp
  edit/mirror_pairs.cpp
  edit/edit_script.cpp         # the ops file of cagekit-cli edit
  edit/cage_validity.cpp       # live checks of a cage being edited, faces named
  edit/soft_selection.cpp      # proportional editing's weights
  edit/snap_to_model.cpp       # CGAL (AABB tree): vertices onto the model at a clearance
  # project/: the editor's project file
  project/project_file.cpp
  # evaluate/: E_c, its shape similarity, the JSON reports
  evaluate/shape_similarity.cpp
  evaluate/evaluate.cpp
  evaluate/report_json.cpp
  # deform/: mean value and Green coordinates and the deformer
  deform/mean_value_coordinates.cpp
  deform/green_coordinates.cpp
  deform/cage_deformer.cpp
  deform/cage_folds.cpp
  deform/mvc_kernel.cpp
  deform/mvc_kernel_avx2.cpp
  deform/mvc_kernel_generic.cpp
  deform/green_kernel.cpp
  deform/green_kernel_avx2.cpp
  deform/green_kernel_generic.cpp
  # animate/: keyframed cage poses, their file and exports (glTF binary, OBJ frames)
  animate/cage_animation.cpp
  animate/animation_export.cpp   # tinygltf
)
target_include_directories(core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(core PUBLIC Eigen3::Eigen OpenMeshCore OpenMeshTools PRIVATE CGAL::CGAL TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
target_compile_definitions(core PUBLIC _USE_MATH_DEFINES)
if(OpenMP_CXX_FOUND)
  target_link_libraries(core PUBLIC OpenMP::OpenMP_CXX)
endif()

# The MVC and Green kernels are vectorised over cage faces with glibc's vector math, which GCC uses only under
# -ffast-math (the kernel is written for it). Built for AVX2+FMA and for plain x86-64, chosen at
# run time.
set(CAGEKIT_KERNEL_FLAGS -O3 -ffast-math -fopenmp-simd)
set_source_files_properties(deform/mvc_kernel_generic.cpp deform/green_kernel_generic.cpp
                            PROPERTIES COMPILE_OPTIONS "${CAGEKIT_KERNEL_FLAGS}")
set_source_files_properties(deform/mvc_kernel_avx2.cpp deform/green_kernel_avx2.cpp
                            PROPERTIES COMPILE_OPTIONS "${CAGEKIT_KERNEL_FLAGS};-mavx2;-mfma")
