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
    editor_deform.cpp
    editor_edit.cpp
    editor_project.cpp
    editor_animation.cpp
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

# The editor driven by real X input events under Xvfb (tests/editor/xdotool_test.sh), each test
# on an X server of its own (tests/editor/with_xvfb.sh). They take the lock "x_display" in turn:
# two of them started together under `xvfb-run -a` once lost their X connections in CI.
if(CAGEKIT_BUILD_EDITOR AND CAGEKIT_BUILD_TESTS)
  find_program(CAGEKIT_XVFB Xvfb)
  find_program(CAGEKIT_XDOTOOL xdotool)
  find_program(CAGEKIT_CONVERT convert)
  if(CAGEKIT_XVFB AND CAGEKIT_XDOTOOL AND CAGEKIT_CONVERT AND EXISTS ${CAGEKIT_DATA_DIR}/cow.off)
    enable_testing()
    add_test(NAME editor_xdotool
      COMMAND ${PROJECT_SOURCE_DIR}/tests/editor/xdotool_test.sh
              $<TARGET_FILE:cagekit> $<TARGET_FILE:cagekit-cli> ${CAGEKIT_DATA_DIR}/cow.off
              ${CMAKE_BINARY_DIR}/editor-test)
    set_tests_properties(editor_xdotool PROPERTIES LABELS editor TIMEOUT 120 RESOURCE_LOCK x_display)
    # Edit mode (issue 24): live checks, a split, a mirrored move, leaving binds, export, evaluate.
    add_test(NAME editor_edit
      COMMAND ${PROJECT_SOURCE_DIR}/tests/editor/edit_test.sh
              $<TARGET_FILE:cagekit> $<TARGET_FILE:cagekit-cli> ${CAGEKIT_DATA_DIR}/cow.off
              ${CMAKE_BINARY_DIR}/editor-edit-test)
    set_tests_properties(editor_edit PROPERTIES LABELS editor TIMEOUT 150 RESOURCE_LOCK x_display)
    # Issue 26: the symmetry choice gives a symmetric cage, mirrored editing pairs every vertex,
    # the plane is a layer.
    add_test(NAME editor_symmetry
      COMMAND ${PROJECT_SOURCE_DIR}/tests/editor/symmetry_test.sh
              $<TARGET_FILE:cagekit> ${CAGEKIT_DATA_DIR}/cow.off ${CMAKE_BINARY_DIR}/editor-symmetry-test)
    set_tests_properties(editor_symmetry PROPERTIES LABELS editor TIMEOUT 150 RESOURCE_LOCK x_display)
    # Bug 5 of issue 25: the finalists' E_c says whose it is (armadillo carries two sizes through).
    if(EXISTS ${CAGEKIT_DATA_DIR}/armadillo.off)
      add_test(NAME editor_finalists
        COMMAND ${PROJECT_SOURCE_DIR}/tests/editor/finalists_test.sh
                $<TARGET_FILE:cagekit> ${CAGEKIT_DATA_DIR}/armadillo.off ${CMAKE_BINARY_DIR}/editor-finalists-test)
      set_tests_properties(editor_finalists PROPERTIES LABELS editor TIMEOUT 150 RESOURCE_LOCK x_display)
    endif()
  endif()
  find_program(CAGEKIT_PYTHON3 python3)
  if(CAGEKIT_XVFB AND CAGEKIT_XDOTOOL AND CAGEKIT_CONVERT AND CAGEKIT_PYTHON3 AND EXISTS ${CAGEKIT_DATA_DIR}/cow.off)
    # tests/editor/NAME_test.sh EDITOR cow.off WORKDIR, label "editor".
    foreach(name deform     # live deformation: bind, drag a cage vertex, export, undo
                 navigation # camera schemes, the Preferences dialog, the resizable side panel
                 green      # Green coordinates: switch, drag, switch back keeping the edit, undo
                 animation  # keys, scrubbing, playback, the .glb and the frames
                 project)   # save and open a project, a changed model, the autosave after a kill
      add_test(NAME editor_${name}
        COMMAND ${PROJECT_SOURCE_DIR}/tests/editor/${name}_test.sh
                $<TARGET_FILE:cagekit> ${CAGEKIT_DATA_DIR}/cow.off ${CMAKE_BINARY_DIR}/editor-${name}-test)
      set_tests_properties(editor_${name} PROPERTIES LABELS editor TIMEOUT 150 RESOURCE_LOCK x_display)
    endforeach()
  endif()
endif()
