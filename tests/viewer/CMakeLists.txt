# `shadelab view` in a real window under an Xvfb the test starts: scripted screenshots match
# `shadelab render` of the same state, a saved edit shows within frames, a compile error keeps
# the last good program and says where. Skipped (exit 77) where Xvfb is missing, except under CI.
if(TARGET shadelab_viewer)
  foreach(case screenshots_match_render reload compile_error bad_config caillou_water)
    add_test(NAME viewer.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_cases.sh $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(viewer.${case} PROPERTIES LABELS viewer TIMEOUT 300 SKIP_RETURN_CODE 77)
  endforeach()
  # The panel cache against ImGui drawing straight into the window (same Xvfb set-up).
  add_executable(test_panel_cache test_panel_cache.cpp)
  target_include_directories(test_panel_cache PRIVATE ${PROJECT_SOURCE_DIR}/harness/src)
  target_link_libraries(test_panel_cache PRIVATE shadelab_viewer PkgConfig::EPOXY PkgConfig::GLFW PkgConfig::IMGUI)
  add_test(NAME viewer.panel_cache
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_cases.sh $<TARGET_FILE:test_panel_cache> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/panel_cache panel_cache
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(viewer.panel_cache PROPERTIES LABELS viewer TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
