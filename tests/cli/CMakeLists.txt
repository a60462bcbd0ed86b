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
