# generate_tests: the text parser's behaviour tests and its regression set
# (tests/data/parser_regression.jsonl). Builds its taxonomy from data/taxonomy.tsv, so it
# needs no KB. Added by tests/CMakeLists.txt with add_subdirectory(generate).
add_executable(generate_tests
  generate_fixture.cpp
  edit_distance_test.cpp
  tokenizer_test.cpp
  lexicon_test.cpp
  text_parser_test.cpp
  parse_output_test.cpp
  regression_test.cpp
  mentions_test.cpp
  imperatives_test.cpp
  room_furnishing_test.cpp
  reference_test.cpp
  quantity_test.cpp
  constructions_test.cpp
  long_text_test.cpp
  scene_output_test.cpp
  metrics_test.cpp
  plausibility_test.cpp
  judge_tool_test.cpp
  camera_test.cpp
  render_test.cpp
  editor_test.cpp
  natural_commands_test.cpp
  edit_phrasing_test.cpp
  edit_session_test.cpp
  generation_faults_test.cpp
  stated_placement_test.cpp
  support_inference_test.cpp
  surface_fit_test.cpp
  real_kb.cpp
  model_fixture.cpp
  generation_test.cpp
  english_test.cpp
  layout_test.cpp
  stages_test.cpp
  model_choice_test.cpp
  generate_cli_test.cpp
  ../kb/kb_fixture.cpp
)
target_include_directories(generate_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(generate_tests PRIVATE generate kb util GTest::gtest_main nlohmann_json::nlohmann_json sceneseer_warnings)
target_compile_definitions(generate_tests PRIVATE
  SCENESEER_DATA_DIR="${SCENESEER_DATA_DIR}"
  SCENESEER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
  SCENESEER_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  SCENESEER_SHARED_DIR="${SCENESEER_SHARED_DIR}")
add_dependencies(generate_tests generate_tool kbuild_tool)
gtest_discover_tests(generate_tests DISCOVERY_TIMEOUT 60)
