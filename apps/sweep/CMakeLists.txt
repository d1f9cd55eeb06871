add_executable(grabcut3d_sweep sweep.cpp)
target_link_libraries(grabcut3d_sweep PRIVATE
  grabcut3d::core grabcut3d::synthetic grabcut3d::evaluation grabcut3d_app_common)
target_compile_options(grabcut3d_sweep PRIVATE -Wall -Wextra)
