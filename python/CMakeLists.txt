# The Python package: python/stripview (pure Python: argument checks, the API and its docs)
# and the pybind11 module _stripview over the libraries, put together in
# ${PROJECT_BINARY_DIR}/python/stripview, where PYTHONPATH=build/python imports it. pytest
# runs python/tests under ctest (label python).
# Debian's Python (its numpy, pytest and nbclient), not another one first on PATH (pyenv).
# The interpreter's own path (python3.11), as python/setup.py passes it from a venv.
if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  file(REAL_PATH /usr/bin/python3 _debian_python)
  set(PYTHON_EXECUTABLE ${_debian_python} CACHE FILEPATH "The Python the package is built for")
endif()
set(PYBIND11_PYTHON_VERSION 3)
find_package(pybind11 CONFIG REQUIRED)
set(_package ${PROJECT_BINARY_DIR}/python/stripview)
pybind11_add_module(_stripview src/module.cpp)
target_link_libraries(_stripview PRIVATE stripview_still stripview_analysis)
set_target_properties(_stripview PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_package})
file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stripview/*.py)
foreach(f ${_py})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${_package}/${n} COPYONLY)
endforeach()
# cmake --install puts the package where Debian's Python finds packages under the prefix
# (/usr/local/lib/python3/dist-packages by default).
install(TARGETS _stripview LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/stripview)
install(FILES ${_py} DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/stripview)

if(STRIPVIEW_TESTS)
  add_test(NAME python.pytest
           COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS python
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STRIPVIEW_BIN=$<TARGET_FILE:stripview>")
  # pip install ./python, offline, into a fresh virtual environment; then imported from
  # elsewhere. It builds in this build tree (a no-op: built already), so alone (RUN_SERIAL).
  add_test(NAME python.pip_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip-install.sh ${PYTHON_EXECUTABLE} ${PROJECT_BINARY_DIR})
  set_tests_properties(python.pip_install PROPERTIES LABELS python RUN_SERIAL TRUE)
endif()
