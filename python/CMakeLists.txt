# The Python module playful._playful (pybind11) and the package it belongs to, laid out in the
# build tree as <build>/python/playful/ (PYTHONPATH=<build>/python imports it), and its pytest
# suite, one ctest per file python/tests/test_*.py.
pybind11_add_module(_playful MODULE src/module.cpp src/support.cpp)
target_link_libraries(_playful PRIVATE playful::playful)
# the static libraries' symbols stay inside the module: calls among them are direct, as in the
# programs, not through the PLT, and nothing clashes with other extensions
target_link_options(_playful PRIVATE -Wl,--exclude-libs,ALL)
target_compile_definitions(_playful PRIVATE PLAYFUL_VERSION="${PROJECT_VERSION}")
set_target_properties(_playful PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/playful)
playful_warnings(_playful)

# the package's Python files beside the module (cmake/PlayfulPythonFiles.cmake)
include(PlayfulPythonFiles)
playful_python_files()
add_dependencies(_playful playful_python_files)

# cmake --install puts the package, module and Python files, under the prefix's site-packages
# (for the interpreter it was built for): PYTHONPATH=<prefix>/<that folder> imports it
set(PLAYFUL_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "where cmake --install puts the playful Python package, below the prefix")
install(TARGETS _playful LIBRARY DESTINATION ${PLAYFUL_PYTHON_INSTALL_DIR}/playful)
install(DIRECTORY playful/ DESTINATION ${PLAYFUL_PYTHON_INSTALL_DIR}/playful
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

if(PLAYFUL_BUILD_TESTS)
  find_program(BASH bash REQUIRED)
  # pytest (python3-pytest); without it each test is skipped
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(src IN LISTS tests)
    get_filename_component(name ${src} NAME_WE)
    if(no_pytest)
      add_test(NAME python.${name} COMMAND ${BASH} -c "echo 'SKIP: pytest not found'; exit 77")
    else()
      # no cache nor bytecode written into the source tree
      add_test(NAME python.${name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${src}
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;PLAYFUL_BIN=${PROJECT_BINARY_DIR}/bin;PLAYFUL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endif()
    set_tests_properties(python.${name} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  endforeach()
  # pip install into a venv, the module taken from this build
  add_test(NAME python.pip_install
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip_install ${Python3_EXECUTABLE})
  set_tests_properties(python.pip_install PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
