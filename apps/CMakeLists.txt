find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
# What the programs share: the command-line step (common/command_line.h) and the flags of the
# parameters (common/parameter_options.h).
add_library(grabcut3d_app_common STATIC common/parameter_options.cpp)
target_include_directories(grabcut3d_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(grabcut3d_app_common PUBLIC grabcut3d::algorithm Boost::program_options)
target_compile_options(grabcut3d_app_common PRIVATE -Wall -Wextra)
add_subdirectory(cli)
add_subdirectory(sweep)
add_subdirectory(eval)
add_subdirectory(viewer)
add_subdirectory(bench)
