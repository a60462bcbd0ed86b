# CLI behaviour: usage errors, compile errors located, endless loops as timeouts, NaN counted.
set(CLI_CASES no_verb unknown_option missing_submission unknown_lab reference_full_marks template_scores_low
    wrong_colour_loses_points syntax_error_located endless_loop_timeout crash_verdict nan_counted include_escape_refused
    render_view exports symlink_cheats_refused latin1_diagnostic list)
foreach(case ${CLI_CASES})
  add_test(NAME cli.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_cases.sh $<TARGET_FILE:shadelab>
                   ${PROJECT_SOURCE_DIR}/tests/fixtures ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# No line of a reference file reaches any output, whatever the submission tries (issue 13).
add_test(NAME cli.reference_never_quoted
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reference_secrecy.sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work/reference_never_quoted
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.reference_never_quoted PROPERTIES LABELS cli TIMEOUT 180)

# Exercise objects linked per draw: an unused broken or clashing file costs nothing, a wrong
# signature is located in the student's file.
foreach(case unused_file_costs_nothing wrong_signature_located hung_file_costs_one_timeout)
  add_test(NAME cli.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/linking_cases.sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# Truthful exit codes and unforgeable output: instructor input errors located (exit 2), output
# paths and option values checked before grading, link loops as verdicts, control bytes escaped.
set(INPUT_CASES reference_syntax_error glue_syntax_error output_paths output_is_input option_values memory_floor
    reference_draws_nothing link_loop control_bytes)
foreach(case ${INPUT_CASES})
  add_test(NAME cli.input.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/input_cases.sh $<TARGET_FILE:shadelab>
                   ${PROJECT_SOURCE_DIR}/tests/fixtures ${CMAKE_CURRENT_BINARY_DIR}/work/input/${case} ${case}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.input.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# Lifecycle: no render worker outlives its grader (kill -9, SIGTERM), a dead reference worker is
# retried, and a later run sweeps the temp files and partial folders a killed run left.
set(LIFECYCLE_CASES kill9_leaves_no_worker sigterm_cleans_up reference_worker_restarted stale_temps_swept
    report_partials_swept)
foreach(case ${LIFECYCLE_CASES})
  add_test(NAME cli.lifecycle.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lifecycle_cases.sh $<TARGET_FILE:shadelab>
                   ${PROJECT_SOURCE_DIR}/tests/fixtures ${CMAKE_CURRENT_BINARY_DIR}/work/lifecycle.${case} ${case}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.lifecycle.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# Renders that must agree: animated texture layers follow the uniform the shader reads.
foreach(case caustic_frames_follow_fps)
  add_test(NAME cli.render.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cases.sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/render/${case} ${case}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.render.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# `shadelab gradescope`: the autograder zip, and its run_autograder run on flat, folder, empty,
# linked and ambiguous uploads, a failing shadelab and a time limit (always a results.json).
set(GRADESCOPE_CASES package reference_full_marks wrong_loses_points compile_error_shown empty_submission
    grading_fails time_limit links_ignored two_labs bad_input)
foreach(case ${GRADESCOPE_CASES})
  add_test(NAME cli.gradescope.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gradescope_cases.sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/gradescope.${case} ${case}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.gradescope.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# Class scale (issue 14): a hung program costs one timeout, --budget, progress, --check and
# --exercise globs, a compile error shown once, --fail-under, run metadata.
set(CLASS_SCALE_CASES timeout_stops_check budget_exhausted progress_lines no_color check_glob compile_error_once
    fail_under run_metadata)
foreach(case ${CLASS_SCALE_CASES})
  add_test(NAME cli.class.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/class_scale_cases.sh $<TARGET_FILE:shadelab>
                   ${PROJECT_SOURCE_DIR}/tests/fixtures ${CMAKE_CURRENT_BINARY_DIR}/work/class.${case} ${case}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.class.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# Exports that import: JUnit valid against tests/junit-10.xsd (xmllint), Gradescope's fields, the
# class gradebook as CSV; compare's idiff-like exit codes (0 pass, 1 warn, 2 fail, 4 bad input).
set(EXPORT_CASES junit_pass_fail junit_timeout junit_crash gradescope gradebook compare_exit_codes)
foreach(case ${EXPORT_CASES})
  add_test(NAME cli.export.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_cases.sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/export.${case} ${case}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.export.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
