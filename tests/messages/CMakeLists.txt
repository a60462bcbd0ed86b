# The message catalogue: every key in English and French with the same placeholders.
add_executable(test_messages test_messages.cpp)
target_link_libraries(test_messages PRIVATE shadelab_core)
add_test(NAME unit.messages COMMAND test_messages)
set_tests_properties(unit.messages PROPERTIES LABELS unit)
