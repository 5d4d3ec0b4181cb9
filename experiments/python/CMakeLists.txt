# The pdrbench Python package: pdrbench/_core (the bindings) plus its pure-Python files, laid out
# in <build>/python so that PYTHONPATH=build/python imports it, and installed where the
# interpreter it was built for looks for packages.
set(pkg_dir "${PROJECT_BINARY_DIR}/python/pdrbench")
# The static libraries end up inside a shared object: position-independent code (only these, so
# the executables keep their flags).
foreach(lib pdr_engine pdr_stats pdr_datasets pdr_catalog pdr_reports pdr_experiments)
  get_target_property(type ${lib} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()
file(GLOB module_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
pybind11_add_module(pdrbench_python MODULE NO_EXTRAS ${module_srcs})
set_target_properties(pdrbench_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY "${pkg_dir}")
target_link_libraries(pdrbench_python PRIVATE pdr::experiments pdr::options)
target_compile_definitions(pdrbench_python PRIVATE PDR_VERSION="${PROJECT_VERSION}")

set(pkg_files __init__.py __init__.pyi algorithm.py algorithm.pyi stats.py stats.pyi py.typed)
foreach(f ${pkg_files})
  configure_file(pdrbench/${f} "${pkg_dir}/${f}" COPYONLY)
endforeach()

# Install into the interpreter's own platlib (Debian: /usr/local/lib/python3.X/dist-packages for
# the /usr/local prefix), relative to the prefix when it lies inside it.
if(NOT DEFINED PDR_PYTHON_INSTALL_DIR)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${platlib}" NORMALIZE inside)
  if(rc EQUAL 0 AND inside)
    file(RELATIVE_PATH platlib "${CMAKE_INSTALL_PREFIX}" "${platlib}")
  else()  # another prefix: its own site-packages, to be put on PYTHONPATH
    set(platlib "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
  endif()
  set(PDR_PYTHON_INSTALL_DIR "${platlib}" CACHE PATH "Where cmake --install puts the pdrbench package (relative: to the prefix)")
endif()
message(STATUS "Python module: installs into ${PDR_PYTHON_INSTALL_DIR}/pdrbench")
install(TARGETS pdrbench_python LIBRARY DESTINATION "${PDR_PYTHON_INSTALL_DIR}/pdrbench")
list(TRANSFORM pkg_files PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/pdrbench/")
install(FILES ${pkg_files} DESTINATION "${PDR_PYTHON_INSTALL_DIR}/pdrbench")
