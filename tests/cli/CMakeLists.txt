# One CTest per case of a case script: named PREFIX.CASE, run as
# `bash SCRIPT SHADELAB DATA WORKDIR CASE`, DATA being the test fixtures or the project root.
function(add_cli_cases prefix script data)
  if(data STREQUAL "fixtures")
    set(data ${PROJECT_SOURCE_DIR}/tests/fixtures)
  else()
    set(data ${PROJECT_SOURCE_DIR})
  endif()
  foreach(case ${ARGN})
    add_test(NAME ${prefix}.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:shadelab> ${data}
                     ${CMAKE_CURRENT_BINARY_DIR}/work/${prefix}.${case} ${case}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${prefix}.${case} PROPERTIES LABELS cli TIMEOUT 120)
  endforeach()
endfunction()

# CLI behaviour: usage errors, compile errors located, endless loops as timeouts, NaN counted.
set(CLI_CASES no_verb unknown_option missing_submission unknown_lab reference_full_marks template_scores_low
    wrong_colour_loses_points syntax_error_located endless_loop_timeout crash_verdict nan_counted include_escape_refused
    render_view exports symlink_cheats_refused latin1_diagnostic list)
add_cli_cases(cli cli_cases.sh fixtures ${CLI_CASES})

# No line of a reference file reaches any output, whatever the submission tries (issue 13).
add_test(NAME cli.reference_never_quoted
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_reference_secrecy.sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work/reference_never_quoted
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.reference_never_quoted PROPERTIES LABELS cli TIMEOUT 400)   # grades two labs cold, references included

# Exercise objects linked per draw: an unused broken or clashing file costs nothing, a wrong
# signature is located in the student's file.
add_cli_cases(cli linking_cases.sh project unused_file_costs_nothing wrong_signature_located hung_file_costs_one_timeout
              vertex_stage_exercise second_worker_same_verdicts)

# Truthful exit codes and unforgeable output: instructor input errors located (exit 2), output
# paths and option values checked before grading, link loops as verdicts, control bytes escaped.
set(INPUT_CASES reference_syntax_error glue_syntax_error output_paths output_is_input option_values memory_floor
    reference_draws_nothing link_loop control_bytes)
add_cli_cases(cli.input input_cases.sh fixtures ${INPUT_CASES})

# Lifecycle: no render worker outlives its grader (kill -9, SIGTERM), a dead reference worker is
# retried, and a later run sweeps the temp files and partial folders a killed run left.
set(LIFECYCLE_CASES kill9_leaves_no_worker sigterm_cleans_up reference_worker_restarted stale_temps_swept
    report_partials_swept)
add_cli_cases(cli.lifecycle lifecycle_cases.sh fixtures ${LIFECYCLE_CASES})

# Renders that must agree: animated texture layers follow the uniform the shader reads; the
# unoptimised JIT of the render workers draws the pixels the optimised one does.
add_cli_cases(cli.render render_cases.sh project caustic_frames_follow_fps unoptimised_jit_same_pixels)
set_tests_properties(cli.render.unoptimised_jit_same_pixels PROPERTIES TIMEOUT 400)  # two cold grades of three labs

# `shadelab gradescope`: the autograder zip, and its run_autograder run on flat, folder, empty,
# linked and ambiguous uploads, a failing shadelab and a time limit (always a results.json).
set(GRADESCOPE_CASES package reference_full_marks wrong_loses_points compile_error_shown empty_submission
    grading_fails time_limit links_ignored two_labs bad_input)
add_cli_cases(cli.gradescope gradescope_cases.sh project ${GRADESCOPE_CASES})

# Class scale (issue 14): a hung program costs one timeout, --budget, progress, --check and
# --exercise globs, a compile error shown once, --fail-under, run metadata.
set(CLASS_SCALE_CASES timeout_stops_check budget_exhausted progress_lines no_color check_glob compile_error_once
    fail_under run_metadata)
add_cli_cases(cli.class class_scale_cases.sh fixtures ${CLASS_SCALE_CASES})

# Exports that import: JUnit valid against tests/junit-10.xsd (xmllint), Gradescope's fields, the
# class gradebook as CSV; compare's idiff-like exit codes (0 pass, 1 warn, 2 fail, 4 bad input).
set(EXPORT_CASES junit_pass_fail junit_timeout junit_crash gradescope gradebook compare_exit_codes)
add_cli_cases(cli.export export_cases.sh project ${EXPORT_CASES})

# Issue 9: bench (a Pareto front, POM error falling with the layer count, a submission's POM
# placed on the reference's curve, the report's section), stress (the ÷ z blow-up, offset
# limiting bounded, the caustic time's float precision), and the grade's skips (a cached
# re-grade renders nothing, one edit renders only its checks, an untouched template); bench
# --grading (the mistakes caught per setting) and a graded stress check.
add_cli_cases(cli.bench bench_cases.sh project bench_front_and_pom bench_submission bench_bad_input stress_parallax
              stress_caustic_time cached_regrade_renders_nothing template_not_attempted regrade_one_exercise
              grading_bench_counts stress_check_graded)
set_tests_properties(cli.bench.bench_front_and_pom cli.bench.bench_submission cli.bench.regrade_one_exercise
                     PROPERTIES LABELS "cli;slow" TIMEOUT 300)
set_tests_properties(cli.bench.grading_bench_counts PROPERTIES LABELS "cli;slow" TIMEOUT 600)
# Uniform names (issue 7): a misspelt one on the command line or in lab.toml is exit 2 with the
# file, the line and the nearest valid name; the bundled labs still load.
add_cli_cases(cli.uniforms uniform_cases.sh project set_typo sweep_axis_typo check_params_typo random_params_typo
              random_seeds_typo
              step_params_typo real_labs_load)

# `shadelab mutate` (issue 8): on the tiny lab with tests/fixtures/mutate/colour.glsl as its
# reference, mutants killed, surviving, equivalent and stillborn where the fixture says they are;
# the cap; bad input; the report's section. And one real exercise whose checks kill every mutant (slow).
add_cli_cases(cli.mutate mutate_cases.sh fixtures tiny_verdicts max_mutants bad_input report_section)
add_cli_cases(cli.mutate mutate_cases.sh project parallax_uv_all_killed)
set_tests_properties(cli.mutate.parallax_uv_all_killed PROPERTIES LABELS "cli;slow" TIMEOUT 600)

# Student-facing text in French and English: --lang and [lab] lang, bad language tables (issue 10).
add_cli_cases(cli.lang language_cases.sh project known_mistake_fr_en bad_language_table lang_option_values)
