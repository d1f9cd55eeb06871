# The Python module's tests (pytest), one ctest entry per file, labelled python: they run in
# scripts/test.sh (every label) but not in the sanitized run, whose build has no Python module
# (modules/python/CMakeLists.txt says why).
set(python_tests
  test_segment.py test_bad_inputs.py test_threads.py test_cloud_frame.py test_open3d.py
  test_readme.py)
if(NOT TARGET grabcut3d_python OR NOT GRABCUT3D_BUILD_APPS)
  # Said where it is looked for: a skipped test, exit 77, with the reason.
  add_test(NAME python_module
    COMMAND sh -c "echo 'skipped: the Python module or the grabcut3d CLI is not built (see the configure output: pybind11-dev, python3-dev, GRABCUT3D_BUILD_PYTHON, GRABCUT3D_BUILD_APPS)'; exit 77")
  set_tests_properties(python_module PROPERTIES SKIP_RETURN_CODE 77 LABELS python)
  return()
endif()
get_target_property(python grabcut3d_python GRABCUT3D_PYTHON_EXECUTABLE)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
    COMMAND ${python} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES
    TIMEOUT 600 LABELS python SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;GRABCUT3D_CLI=$<TARGET_FILE:grabcut3d>;GRABCUT3D_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")
endforeach()
