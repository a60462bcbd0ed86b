# The exports on grade results the CLI cannot produce with the tiny lab: several labs, a student
# graded on fewer labs or not at all, skip and warn verdicts, multi-line messages, no stats.
add_executable(test_exports test_exports.cpp)
target_link_libraries(test_exports PRIVATE shadelab_core)
add_test(NAME unit.exports COMMAND test_exports)
set_tests_properties(unit.exports PROPERTIES LABELS unit)
