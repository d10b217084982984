# The Blender add-on (blender/cagekit_blender/): zipped into build/blender/cagekit_blender.zip for
# Edit > Preferences > Add-ons > Install from File, and tested headless when Blender is there.
set(CAGEKIT_ADDON_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/cagekit_blender/__init__.py
  ${CMAKE_CURRENT_SOURCE_DIR}/cagekit_blender/module_path.py
  ${CMAKE_CURRENT_SOURCE_DIR}/cagekit_blender/operators.py
  ${CMAKE_CURRENT_SOURCE_DIR}/cagekit_blender/panels.py)
set(CAGEKIT_ADDON_ZIP ${CMAKE_BINARY_DIR}/blender/cagekit_blender.zip)
add_custom_command(OUTPUT ${CAGEKIT_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/blender
  COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_SOURCE_DIR}
          ${CMAKE_COMMAND} -E tar cf ${CAGEKIT_ADDON_ZIP} --format=zip -- cagekit_blender/__init__.py
          cagekit_blender/module_path.py cagekit_blender/operators.py cagekit_blender/panels.py
  DEPENDS ${CAGEKIT_ADDON_SOURCES}
  COMMENT "Zipping the Blender add-on")
add_custom_target(cagekit-blender-addon ALL DEPENDS ${CAGEKIT_ADDON_ZIP})

find_program(CAGEKIT_BLENDER blender)
if(CAGEKIT_BUILD_TESTS AND CAGEKIT_BLENDER AND TARGET cagekit-python AND EXISTS ${CAGEKIT_DATA_DIR}/cow.off)
  enable_testing()
  # Installs the zip into a fresh user folder, enables it, cages cow, binds, moves the cage.
  add_test(NAME blender_addon
    COMMAND ${CMAKE_COMMAND} -E env
            CAGEKIT_PYTHON=${CMAKE_BINARY_DIR}/python
            CAGEKIT_ADDON_ZIP=${CAGEKIT_ADDON_ZIP}
            CAGEKIT_DATA_DIR=${CAGEKIT_DATA_DIR}
            BLENDER_USER_CONFIG=${CMAKE_BINARY_DIR}/blender-test/config
            BLENDER_USER_SCRIPTS=${CMAKE_BINARY_DIR}/blender-test/scripts
            ${CAGEKIT_BLENDER} -b --factory-startup --python-exit-code 1
            --python ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_addon.py)
  set_tests_properties(blender_addon PROPERTIES LABELS python TIMEOUT 300)
  add_dependencies(cagekit-blender-addon cagekit-python)
elseif(NOT CAGEKIT_BLENDER)
  message(STATUS "cagekit: blender not found, the add-on's test is skipped (apt-get install blender)")
elseif(NOT TARGET cagekit-python)
  message(STATUS "cagekit: no Python module, the Blender add-on's test is skipped")
endif()
