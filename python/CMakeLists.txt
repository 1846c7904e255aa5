# The Python module (import snake_dc): pybind11 (Debian's pybind11-dev) over the controller's loop,
# the simulator behind the HAL and the experiment harness, installed where colcon puts a
# package's Python modules (lib/python3.X/site-packages: `source install/setup.bash` sets PYTHONPATH).
# Debian's Python (the one colcon, the tests and a user's `python3` after setup.bash run), not a
# pyenv or venv one that happens to come first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)
# NO_EXTRAS: no link-time optimisation (its lto-wrapper warns on 2 cores) and no stripping.
pybind11_add_module(_snake_dc NO_EXTRAS src/snake_dc_module.cpp)
target_link_libraries(_snake_dc PRIVATE snake_dc::controller snake_dc::sim snake_dc::hal snake_dc::experiment
                                        snake_dc::runtime snake_dc::warnings)
set(SNAKE_DC_PYTHON_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages/snake_dc)
# The build tree is a package too (tests import it from there): the module beside __init__.py.
# Installed, it finds snake_dc's shared libraries in <prefix>/lib from its own place (no
# LD_LIBRARY_PATH needed: a plain PYTHONPATH is enough).
set_target_properties(_snake_dc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/snake_dc
                                           INSTALL_RPATH "$ORIGIN/../../..")
configure_file(snake_dc/__init__.py ${PROJECT_BINARY_DIR}/python/snake_dc/__init__.py COPYONLY)
install(TARGETS _snake_dc DESTINATION ${SNAKE_DC_PYTHON_DIR})
install(FILES snake_dc/__init__.py DESTINATION ${SNAKE_DC_PYTHON_DIR})
