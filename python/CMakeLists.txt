# `import probebake` (python/probebake_module.cpp), built where pybind11 is installed (Debian:
# pybind11-dev, python3-dev) into build/python/; tests/python/ runs it with pytest through ctest.
# Debian's python3 first: a pyenv or venv python earlier in PATH lacks Debian's numpy and pytest.
find_program(PROBEBAKE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PROBEBAKE_PYTHON3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE ${PROBEBAKE_PYTHON3})
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found (Debian: pybind11-dev): the Python module is not built")
  return()
endif()
pybind11_add_module(probebake_python probebake_module.cpp)
set_target_properties(probebake_python PROPERTIES OUTPUT_NAME probebake LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(probebake_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(probebake_python PRIVATE probebake_runtime probebake probebake_warnings)
add_dependencies(probebake_python ${PROBEBAKE_OIIO_PLUGIN_NAME})
# Installed where Debian's python3 looks under a prefix (/usr/lib/python3/dist-packages, or
# PREFIX/lib/python3/dist-packages on PYTHONPATH).
install(TARGETS probebake_python LIBRARY DESTINATION lib/python3/dist-packages)
set(PROBEBAKE_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(PROBEBAKE_PYTHON_INTERPRETER ${Python_EXECUTABLE} PARENT_SCOPE)
