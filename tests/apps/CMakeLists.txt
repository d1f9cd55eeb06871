# Application tests: the CLI run as a user runs it, and the installed CMake package used by a
# consumer project.
if(GRABCUT3D_BUILD_APPS)
  add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:grabcut3d> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli PROPERTIES TIMEOUT 300 LABELS apps)
endif()
# The flags of the parameters the tools share (apps/common/parameter_options.h), their
# progress lines (apps/common/progress.h) and their frame pictures (apps/common/rgb_image.h).
if(GRABCUT3D_BUILD_APPS)
  grabcut3d_add_test(test_parameter_options
    SOURCES test_parameter_options.cpp test_progress.cpp test_rgb_image.cpp
    LIBS grabcut3d_app_common)
endif()
# With the Python module, the installed one too (modules/python/CMakeLists.txt installs it).
set(python_install "")
if(TARGET grabcut3d_python)
  get_target_property(python grabcut3d_python GRABCUT3D_PYTHON_EXECUTABLE)
  set(python_install ${python} ${GRABCUT3D_PYTHON_INSTALL_DIR})
endif()
add_test(NAME package_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh
    ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${python_install}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600 LABELS slow)
# grabcut3d_eval on a tiny data set per suite (the real-data ones skip when
# ../shared/datasets is absent).
if(GRABCUT3D_BUILD_APPS)
  foreach(suite synthetic osd psb)
    add_test(NAME eval_${suite}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_eval.sh $<TARGET_FILE:grabcut3d_eval>
        $<TARGET_FILE:grabcut3d> ${PROJECT_SOURCE_DIR}/../shared/datasets ${suite})
    set_tests_properties(eval_${suite} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS apps)
  endforeach()
endif()
# grabcut3d capture on a generated capture (always) and on real Kinect frames (skipped when
# ../shared/datasets is absent).
if(GRABCUT3D_BUILD_APPS)
  foreach(mode generated osd)
    add_test(NAME capture_${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_capture.sh $<TARGET_FILE:grabcut3d>
        ${PROJECT_SOURCE_DIR}/../shared/datasets ${mode})
    set_tests_properties(capture_${mode} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS apps)
  endforeach()
endif()
