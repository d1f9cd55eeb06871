add_executable(grabcut3d
  main.cpp
  generate_command.cpp
  segment_command.cpp)
target_link_libraries(grabcut3d PRIVATE
  grabcut3d::core grabcut3d::synthetic grabcut3d::evaluation
  Boost::program_options nlohmann_json::nlohmann_json)
target_compile_options(grabcut3d PRIVATE -Wall -Wextra)
install(TARGETS grabcut3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
