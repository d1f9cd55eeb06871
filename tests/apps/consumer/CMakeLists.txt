# A project outside grabcut3d that uses its installed package, as a PCL user's would: the whole
# under its old name (grabcut3d::core), one target per module, and the algorithm alone.
cmake_minimum_required(VERSION 3.16)
project(grabcut3d_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(grabcut3d REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE grabcut3d::core grabcut3d::synthetic)
target_compile_definitions(consumer PRIVATE GRABCUT3D_OLD_NAMES)
add_executable(consumer_modules main.cpp)
target_link_libraries(consumer_modules PRIVATE grabcut3d::mesh grabcut3d::synthetic)
add_executable(consumer_algorithm main_algorithm.cpp)
target_link_libraries(consumer_algorithm PRIVATE grabcut3d::algorithm)
