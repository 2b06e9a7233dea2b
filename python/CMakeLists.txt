# The Python module `dsdsa` (pybind11), built into build/python/ for Debian's python3
# (/usr/bin/python3, which has numpy from python3-numpy): PYTHONPATH=build/python python3.
set(PYBIND11_FINDPYTHON ON)
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(dsdsa_python dsdsa_module.cpp)
set_target_properties(dsdsa_python PROPERTIES OUTPUT_NAME dsdsa
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_options(dsdsa_python PRIVATE ${DSDSA_WARNINGS})
target_link_libraries(dsdsa_python PRIVATE dsdsa_core)
set(DSDSA_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
