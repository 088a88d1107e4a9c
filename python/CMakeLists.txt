# The cmdp Python package: cmdp/_cmdp (the bindings, module.cpp and one file per concept) and cmdp/__init__.py, laid out
# in build/python so that PYTHONPATH=build/python imports it from the build tree.
set(PYBIND11_FINDPYTHON ON)
pybind11_add_module(cmdp_python MODULE module.cpp scene.cpp simulator.cpp plans.cpp long_work.cpp)
set_target_properties(cmdp_python PROPERTIES OUTPUT_NAME _cmdp
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/cmdp)
target_link_libraries(cmdp_python PRIVATE cmdp_api)
target_compile_options(cmdp_python PRIVATE -Wall -Wextra)

set(CMDP_PYTHON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmdp/__init__.py)
add_custom_command(TARGET cmdp_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMDP_PYTHON_SOURCES} ${PROJECT_BINARY_DIR}/python/cmdp/
  COMMENT "cmdp Python package in ${PROJECT_BINARY_DIR}/python")
set_property(TARGET cmdp_python APPEND PROPERTY LINK_DEPENDS ${CMDP_PYTHON_SOURCES})

# cmake --install puts the package in the interpreter's site directory.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CMDP_PYTHON_SITE "${python_site}" CACHE PATH "Where cmake --install puts the cmdp Python package")
install(TARGETS cmdp_python LIBRARY DESTINATION ${CMDP_PYTHON_SITE}/cmdp)
install(FILES ${CMDP_PYTHON_SOURCES} DESTINATION ${CMDP_PYTHON_SITE}/cmdp)
