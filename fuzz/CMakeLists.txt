# Fuzz target (libFuzzer, clang only): configure a separate build with
#   CXX=clang++ cmake -S . -B build-fuzz -DCAGEKIT_FUZZ=ON -DCAGEKIT_BUILD_EDITOR=OFF -DCAGEKIT_BUILD_TESTS=OFF
# or run scripts/fuzz.sh.
add_executable(cagekit-fuzz fuzz_load_generate.cpp)
target_link_libraries(cagekit-fuzz PRIVATE core)
target_compile_options(cagekit-fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(cagekit-fuzz PRIVATE -fsanitize=fuzzer)
