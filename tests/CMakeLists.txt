find_package(GTest REQUIRED)
include(GoogleTest)

add_library(test_support STATIC test_shapes.cpp)
target_link_libraries(test_support PUBLIC core GTest::gtest)
target_compile_definitions(test_support PUBLIC
  CAGEKIT_DATA_DIR="${CAGEKIT_DATA_DIR}"
  CAGEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CAGEKIT_CLI="$<TARGET_FILE:cagekit-cli>")

foreach(name test_voxelize test_oriented_box test_mesh_io test_synthetic_cages test_real_models test_refine test_tighten test_cli test_deform test_green test_animate test_bad_input test_edit test_project test_symmetry)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
target_link_libraries(test_animate PRIVATE TinyGLTF::TinyGLTF)  # reads the exported .glb back
add_dependencies(test_cli cagekit-cli)
add_dependencies(test_bad_input cagekit-cli)

# The robustness sweep (issue 5): every closed mesh of libcgal-demo in four poses, label "sweep".
add_test(NAME sweep COMMAND cagekit-sweep --out ${CMAKE_BINARY_DIR}/sweep.md
                                          --keep-failures ${CMAKE_BINARY_DIR}/sweep-failures)
set_tests_properties(sweep PROPERTIES LABELS sweep TIMEOUT 2400)

# Every relative link in README.md and docs/*.md points to a file that exists.
add_test(NAME doc_links COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_links.sh ${PROJECT_SOURCE_DIR})
