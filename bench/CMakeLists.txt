add_executable(cagekit-bench bench_main.cpp)
target_link_libraries(cagekit-bench PRIVATE core)
target_compile_definitions(cagekit-bench PRIVATE CAGEKIT_DATA_DIR="${CAGEKIT_DATA_DIR}")

add_executable(cagekit-bench-deform bench_deform.cpp)
target_link_libraries(cagekit-bench-deform PRIVATE core)
target_compile_definitions(cagekit-bench-deform PRIVATE CAGEKIT_DATA_DIR="${CAGEKIT_DATA_DIR}")

add_executable(cagekit-bench-tight bench_tight.cpp stock_cage.cpp)
target_link_libraries(cagekit-bench-tight PRIVATE core CGAL::CGAL)
target_compile_definitions(cagekit-bench-tight PRIVATE CAGEKIT_DATA_DIR="${CAGEKIT_DATA_DIR}")

add_executable(cagekit-bench-files bench_files.cpp)
target_link_libraries(cagekit-bench-files PRIVATE core)
target_compile_definitions(cagekit-bench-files PRIVATE CAGEKIT_DATA_DIR="${CAGEKIT_DATA_DIR}")
