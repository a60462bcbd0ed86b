# The lab.toml loader: errors carry the file, line and key.
add_executable(test_lab_toml test_lab_toml.cpp)
target_link_libraries(test_lab_toml PRIVATE shadelab_core)
add_test(NAME unit.lab_toml COMMAND test_lab_toml)
set_tests_properties(unit.lab_toml PROPERTIES LABELS unit)

# Uniform names checked at load time wherever a value is given, against [uniforms] and the glue.
add_executable(test_uniform_names test_uniform_names.cpp)
target_link_libraries(test_uniform_names PRIVATE shadelab_core)
add_test(NAME unit.lab_uniform_names COMMAND test_uniform_names)
set_tests_properties(unit.lab_uniform_names PROPERTIES LABELS unit)

# The bundled labs' student-facing texts exist in French and English.
add_executable(test_lab_languages test_lab_languages.cpp)
target_link_libraries(test_lab_languages PRIVATE shadelab_core)
add_test(NAME unit.lab_languages COMMAND test_lab_languages)
set_tests_properties(unit.lab_languages PROPERTIES LABELS unit)
