include(grabcut3dModule)
add_subdirectory(core)
add_subdirectory(synthetic)
add_subdirectory(evaluation)
