# The Python module (experiments/python): built when PDR_PYTHON is on and Python 3 with its
# headers and pybind11 are found; otherwise off with a message. The C++ build never needs Python.
# Sets PDR_PYTHON_ENABLED.
set(PDR_PYTHON_ENABLED OFF)
if(PDR_PYTHON AND PDR_SANITIZE)
  message(STATUS "Python module: off (a sanitized module cannot be loaded by an uninstrumented python)")
elseif(PDR_PYTHON)
  # Debian's interpreter unless the user names one: a python earlier on PATH (pyenv) may lack numpy.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(PDR_PYTHON_ENABLED ON)
    message(STATUS "Python module: on (${Python3_EXECUTABLE}, Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
  elseif(NOT Python3_FOUND)
    message(STATUS "Python module: off (Python 3 with its headers not found: Debian python3-dev)")
  else()
    message(STATUS "Python module: off (pybind11 not found: Debian pybind11-dev)")
  endif()
else()
  message(STATUS "Python module: off (PDR_PYTHON=OFF)")
endif()
if(NOT PDR_PYTHON_ENABLED)  # no stale module from an earlier configuration for .ci/run to test
  file(REMOVE_RECURSE "${PROJECT_BINARY_DIR}/python")
endif()
