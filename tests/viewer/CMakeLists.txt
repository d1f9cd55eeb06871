# The viewer module's camera conversion (no display needed), and the viewer and the render
# command run as a user runs them, under xvfb-run (VTK 9.1 of Debian renders through GLX only).
grabcut3d_add_test(test_viewer
  SOURCES test_vtk_camera.cpp
  LIBS grabcut3d::viewer VTK::RenderingCore
  LABEL viewer)
vtk_module_autoinit(TARGETS test_viewer MODULES VTK::RenderingCore VTK::RenderingOpenGL2)

if(GRABCUT3D_BUILD_APPS)
  add_executable(test_viewer_apps test_viewer_apps.cpp)
  target_link_libraries(test_viewer_apps PRIVATE
    grabcut3d::viewer grabcut3d::synthetic grabcut3d::evaluation grabcut3d::io grabcut3d::cloud
    VTK::IOImage
    GTest::gtest_main)
  target_compile_definitions(test_viewer_apps PRIVATE
    GRABCUT3D_VIEWER_EXE="$<TARGET_FILE:grabcut3d_viewer_app>"
    GRABCUT3D_CLI_EXE="$<TARGET_FILE:grabcut3d>")
  add_dependencies(test_viewer_apps grabcut3d_viewer_app grabcut3d)
  # -a picks a free display number; the lock keeps two xvfb-run from racing for the same one.
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    set(display_prefix ${XVFB_RUN} -a)
  else()
    message(STATUS "xvfb-run not found: the viewer tests need an X display (DISPLAY)")
    set(display_prefix)
  endif()
  foreach(case ReplayedRubberBand ReplayedClicks SecondBox BoxDrawnDuringACut Screenshot
                VertexColours BadInput CaptureReplay CaptureDepthOnly CaptureBadInput)
    add_test(NAME viewer_apps.${case}
      COMMAND ${display_prefix} $<TARGET_FILE:test_viewer_apps> --gtest_filter=*.${case}*)
    set_tests_properties(viewer_apps.${case} PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb LABELS viewer)
  endforeach()
endif()
