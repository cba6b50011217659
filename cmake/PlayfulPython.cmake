# The Python bindings' dependencies: an interpreter that imports numpy (Debian's python3-numpy),
# its headers (python3-dev) and pybind11 (pybind11-dev). Nothing is downloaded.
#   PLAYFUL_PYTHON=AUTO  build the module when all of them are found (the default)
#   PLAYFUL_PYTHON=ON    build it, and fail when one is missing (setup.py asks for this)
#   PLAYFUL_PYTHON=OFF   do not build it
# Sets PLAYFUL_PYTHON_ENABLED and, when on, Python3_EXECUTABLE.
set(PLAYFUL_PYTHON_ENABLED OFF)
if(PLAYFUL_PYTHON STREQUAL "OFF")
  return()
endif()
if(PLAYFUL_PYTHON STREQUAL "ON")
  set(_playful_python_level FATAL_ERROR)
else()
  set(_playful_python_level STATUS)
endif()

# the interpreter: the one given as Python3_EXECUTABLE, else the first python3 that imports
# numpy, the one on PATH first (a python3 of pyenv or conda without numpy in front of the
# system's is passed over for the system's /usr/bin/python3)
if(NOT Python3_EXECUTABLE)
  find_program(PLAYFUL_PATH_PYTHON3 python3)
  foreach(candidate IN ITEMS ${PLAYFUL_PATH_PYTHON3} /usr/bin/python3)
    if(candidate AND EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE _rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "the Python of the bindings")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python3_FOUND)
  message(${_playful_python_level}
          "playful: the Python module is not built: no Python 3 with its headers and numpy "
          "(python3-dev python3-numpy; or set Python3_EXECUTABLE)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(${_playful_python_level}
          "playful: the Python module is not built: pybind11 not found (pybind11-dev)")
  return()
endif()
message(STATUS "playful: the Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}")
set(PLAYFUL_PYTHON_ENABLED ON)
