if(GRABCUT3D_BUILD_APPS)
  set(viewer_binary "")
  if(TARGET grabcut3d_viewer_app)
    set(viewer_binary $<TARGET_FILE:grabcut3d_viewer_app>)
  endif()
  add_test(NAME bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_inputs.sh
    $<TARGET_FILE:grabcut3d> ${PROJECT_SOURCE_DIR} ${viewer_binary})
  set_tests_properties(bad_inputs PROPERTIES TIMEOUT 900 LABELS apps)
endif()
