# generate: understanding English (descriptions and edit commands into scene templates and
# operations) and the `generate` tool. Link Grammar stays inside link_grammar_parser.cpp,
# nlohmann_json inside parse_output.cpp; WordNet is reached through kb::WordNet.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LINK_GRAMMAR REQUIRED IMPORTED_TARGET link-grammar)

# Scene output and judgement (scene JSON, GLB, preview, camera, metrics) and the generation
# pipeline (inference, model selection, layout, evaluation). CGAL stays inside
# mesh_collision_cgal.cpp, stb's image writer inside render_preview.cpp, FLANN inside
# relpos_index_flann.cpp; meshes, glTF and Embree ray casts come from kb (kb/gltf.h, kb/raycast.h).
find_package(CGAL REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# FLANN's single k-d tree is header-only; its index instantiates the lz4 serialisation code, so lz4 is linked.
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
set(GENERATE_SCENE_SOURCES
  atomic_file.cpp
  scene_json.cpp
  scene_geometry.cpp
  relations.cpp
  box_tests.cpp
  mesh_collision_cgal.cpp
  walkable.cpp
  plausibility.cpp
  furniture_roles.cpp
  functional_checks.cpp
  gold_case.cpp
  metrics.cpp
  model_mesh.cpp
  scene_instances.cpp
  render_preview.cpp
  camera.cpp
  scene_glb.cpp
)
set(GENERATE_PIPELINE_SOURCES
  conditions.cpp
  scene_plan.cpp
  count_limits.cpp
  inference.cpp
  model_selection.cpp
  room_elements.cpp
  appearance.cpp
  credits.cpp
  layout.cpp
  layout_room.cpp
  layout_zones.cpp
  layout_proposals.cpp
  layout_score.cpp
  layout_world.cpp
  relpos_index_flann.cpp
  generator.cpp
  evaluation.cpp
  eval_report_html.cpp
  eval_baseline.cpp
)

# Interactive editing (docs/editing.md): the editor, its operations, object resolution and
# the session journal.
set(GENERATE_EDIT_SOURCES
  object_resolution.cpp
  edit_operations.cpp
  edit_in_place.cpp
  edit_phrasing.cpp
  editor.cpp
  editor_session.cpp
  journal.cpp
)

add_library(generate
  ${GENERATE_SCENE_SOURCES}
  ${GENERATE_EDIT_SOURCES}
  ${GENERATE_PIPELINE_SOURCES}
  scene_template.cpp
  edit_distance.cpp
  english.cpp
  lexicon.cpp
  tokenizer.cpp
  link_grammar_parser.cpp
  chunker.cpp
  extract_capacity.cpp
  extract_clauses.cpp
  extract_mentions.cpp
  extract_discourse.cpp
  extract_relations.cpp
  extract_description.cpp
  extract_command.cpp
  extract_report.cpp
  text_parser.cpp
  imperatives.cpp
  parse_output.cpp
)
add_library(sceneseer::generate ALIAS generate)
target_include_directories(generate PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(generate SYSTEM PRIVATE ${FLANN_INCLUDE_DIR})
target_link_libraries(generate PUBLIC kb PRIVATE PkgConfig::LINK_GRAMMAR CGAL::CGAL PkgConfig::STB PkgConfig::LZ4
                                                   nlohmann_json::nlohmann_json Threads::Threads sceneseer_warnings)

# The studio (generate serve): the HTTP API over editing sessions and the page built from npm.
add_subdirectory(serve)

add_executable(generate_tool tool/generate_main.cpp tool/edit_command.cpp tool/line_reader.cpp
  tool/judge_commands.cpp tool/serve_command.cpp)
set_target_properties(generate_tool PROPERTIES OUTPUT_NAME generate RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_link_libraries(generate_tool PRIVATE generate generate_serve kb sceneseer_tool_cli CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads sceneseer_warnings)
target_compile_definitions(generate_tool PRIVATE SCENESEER_STUDIO_PAGE_DIR="${SCENESEER_STUDIO_PAGE_DIR}")
# Line editing and history for `generate edit`: libedit (BSD licence, Debian libedit-dev,
# installed by scripts/setup.sh) through its readline-compatible interface.
pkg_check_modules(LIBEDIT IMPORTED_TARGET libedit)
if(LIBEDIT_FOUND)
  target_compile_definitions(generate_tool PRIVATE SCENESEER_HAVE_READLINE=1)
  target_link_libraries(generate_tool PRIVATE PkgConfig::LIBEDIT)
endif()

# libFuzzer targets: need clang (scripts/fuzz.sh configures a clang build).
if(SCENESEER_BUILD_FUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SCENESEER_BUILD_FUZZER needs clang++ (-fsanitize=fuzzer); configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  # One target per reader: the text parser, the scene file, the edit journal (the kbuild
  # readers' targets are in kbuild/CMakeLists.txt).
  foreach(fuzzer parser_fuzzer scene_file_fuzzer journal_fuzzer)
    add_executable(${fuzzer} fuzz/${fuzzer}.cpp)
    target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${fuzzer} PRIVATE generate kb)
    set_target_properties(${fuzzer} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  endforeach()
endif()
