# The one text filter every output goes through (terminal, JUnit XML, CSV, HTML, JSON).
add_executable(test_text test_text.cpp)
target_link_libraries(test_text PRIVATE shadelab_core)
add_test(NAME unit.text COMMAND test_text)
set_tests_properties(unit.text PROPERTIES LABELS unit)
