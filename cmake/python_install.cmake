# `make install` puts the Python package where the interpreter it was built
# for looks (docs/python.md, "Installing"): for prefix /usr (the Debian
# package) Debian's own lib/python3/dist-packages, for any other prefix
# lib/python3.X/dist-packages, which Debian's python3 searches under
# /usr/local (other prefixes: put that folder on PYTHONPATH). The choice is
# made at install time, as `cmake --install --prefix P` picks the prefix then.
# -DVALGUS_PYTHON_INSTALL_DIR=lib/... (relative to the prefix) overrides it.
set(VALGUS_PYTHON_INSTALL_DIR "" CACHE STRING "Python package folder relative to the prefix (default: chosen at install time)")
set(VALGUS_PYTHON_VERSIONED_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
install(CODE "
  set(VALGUS_PYTHON_DIR \"${VALGUS_PYTHON_INSTALL_DIR}\")
  if(NOT VALGUS_PYTHON_DIR AND CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(VALGUS_PYTHON_DIR lib/python3/dist-packages)
  elseif(NOT VALGUS_PYTHON_DIR)
    set(VALGUS_PYTHON_DIR ${VALGUS_PYTHON_VERSIONED_DIR})
  endif()")
install(TARGETS valgus_python LIBRARY DESTINATION "\${VALGUS_PYTHON_DIR}/valgus")
install(FILES ${VALGUS_PYTHON_FILES} DESTINATION "\${VALGUS_PYTHON_DIR}/valgus")
