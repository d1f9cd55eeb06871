# The Python module's tests (pytest), one ctest entry per file, labelled python: they run in
# scripts/test.sh (every label) and in the sanitized run (scripts/test-sanitized.sh), there with
# the sanitizers' runtimes preloaded into the interpreter.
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
set(environment
  PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
  GRABCUT3D_CLI=$<TARGET_FILE:grabcut3d> GRABCUT3D_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  OMP_NUM_THREADS=1)
if(GRABCUT3D_SANITIZE)
  # The interpreter is not built with ASan: its runtime (and UBSan's) preloaded, first.
  set(preload "")
  foreach(runtime asan ubsan)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${runtime}.so
                    OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND preload ${path})
  endforeach()
  string(JOIN ":" preload ${preload})
  list(APPEND environment LD_PRELOAD=${preload})
endif()
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
    COMMAND ${python} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES
    TIMEOUT 600 LABELS python SKIP_RETURN_CODE 77 ENVIRONMENT "${environment}")
endforeach()
