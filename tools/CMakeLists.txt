# Development tools, built but not installed. make_default_scenes writes the embedded default
# corpus, data/scenes/*.json, through kb's scene writer (data/scenes/README.md).
add_executable(make_default_scenes make_default_scenes.cpp)
set_target_properties(make_default_scenes PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_link_libraries(make_default_scenes PRIVATE kb sceneseer_warnings)
