# The lifecycle module: leftover names, TempFile, and the sweeps that keep a live process's files.
add_executable(lifecycle_unit_test lifecycle_unit_test.cpp)
target_link_libraries(lifecycle_unit_test PRIVATE shadelab_core)
add_test(NAME lifecycle_unit COMMAND lifecycle_unit_test ${CMAKE_CURRENT_BINARY_DIR}/lifecycle_unit_work)
set_tests_properties(lifecycle_unit PROPERTIES LABELS unit)
