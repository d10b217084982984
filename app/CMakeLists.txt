add_executable(cagekit-cli cli_main.cpp)
target_link_libraries(cagekit-cli PRIVATE core)

# The editor: GLFW + Dear ImGui + OpenGL 3.3 core, drawing core/'s stages through render/.
if(CAGEKIT_BUILD_EDITOR)
  add_subdirectory(${PROJECT_SOURCE_DIR}/render ${CMAKE_BINARY_DIR}/render)
  find_package(glfw3 3.3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  # Debian's libimgui.a holds the GLFW and OpenGL 3 backends and needs -lstb (static libs).
  pkg_check_modules(IMGUI REQUIRED imgui)
  add_executable(cagekit
    editor_main.cpp
    editor_actions.cpp
    editor_files.cpp
    editor_panels.cpp
    editor_scene.cpp)
  target_include_directories(cagekit PRIVATE ${IMGUI_STATIC_INCLUDE_DIRS} /usr/include/imgui/backends)
  target_compile_definitions(cagekit PRIVATE
    CAGEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CAGEKIT_DATA_DIR="${CAGEKIT_DATA_DIR}")
  target_link_directories(cagekit PRIVATE ${IMGUI_STATIC_LIBRARY_DIRS})
  target_link_libraries(cagekit PRIVATE render core glfw ${IMGUI_STATIC_LIBRARIES} Threads::Threads)
  find_package(Threads REQUIRED)
endif()
