# Fuzz targets. With GRABCUT3D_FUZZ=ON and clang they are libFuzzer programs (fuzz_prompt,
# fuzz_segment, fuzz_ply; docs/robustness.md has the commands); otherwise they are built with a small
# driver that replays the seed corpus, which ctest runs as a smoke test.
foreach(target prompt segment ply)
  if(GRABCUT3D_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp standalone_main.cpp)
    add_test(NAME fuzz_smoke_${target}
      COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_smoke_${target} PROPERTIES LABELS apps)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE grabcut3d::core)
endforeach()
