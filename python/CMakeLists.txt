# The Python module, for Debian's own interpreter: pybind11 and numpy are Debian packages built for it, and
# another python3 first on PATH may have neither (docs/python.md).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

# The package as the build tree holds it: PYTHONPATH=<build>/python imports it.
set(package_dir ${PROJECT_BINARY_DIR}/python/groundhog)
pybind11_add_module(groundhog_python MODULE NO_EXTRAS module.cpp)
set_target_properties(groundhog_python PROPERTIES OUTPUT_NAME _groundhog LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(groundhog_python PRIVATE groundhog_app)
groundhog_target_defaults(groundhog_python)
add_custom_command(TARGET groundhog_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/groundhog/__init__.py
          ${package_dir}/__init__.py
  VERBATIM)

# Where Debian's python3 looks for packages under the prefix (/usr/local/lib/python3.11/dist-packages).
set(GROUNDHOG_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the groundhog package, under the prefix")
install(TARGETS groundhog_python LIBRARY DESTINATION ${GROUNDHOG_PYTHON_INSTALL_DIR}/groundhog)
install(FILES groundhog/__init__.py DESTINATION ${GROUNDHOG_PYTHON_INSTALL_DIR}/groundhog)

if(GROUNDHOG_BUILD_TESTS)
  # pytest, one CTest test a file (label: python).
  foreach(suite scenario run memory environment)
    add_test(NAME python_${suite}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GROUNDHOG_BINARY=$<TARGET_FILE:groundhog>;GROUNDHOG_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  # The examples run, with short settings, their pictures into the test's folder.
  add_test(NAME python_examples
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mpl
                   sh -c "${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/office_models.py --days 2 --out examples && ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/own_controller.py --episodes 2 --episode-s 60 --out examples && test -s examples/bumps_per_day.png && test -s examples/noon_v_maps.png && test -s examples/own_controller.png"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_examples PROPERTIES LABELS python)
endif()
