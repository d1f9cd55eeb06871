# A project outside grabcut3d that uses its installed package, as a PCL user's would.
cmake_minimum_required(VERSION 3.16)
project(grabcut3d_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(grabcut3d REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE grabcut3d::core grabcut3d::synthetic)
