# kb: the runtime library that reads a KB (models, taxonomy, priors) and the `kb` tool.
# Public headers name no third-party types; SQLite stays inside sqlite_db.cpp, WordNet inside
# wordnet.cpp (the lexical database behind the taxonomy, shared by kbuild and generate), tinygltf
# inside gltf_reader_tinygltf.cpp, stb inside texture_stb.cpp and Embree inside raycast_embree.cpp
# (the mesh, its glTF codec and ray casting, shared by kbuild and generate alike).
find_package(PkgConfig REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# The schema is compiled into the library so that tools never depend on the source tree.
file(READ "${SCENESEER_SCHEMA_DIR}/kb.sql" KB_SCHEMA_SQL)
configure_file(schema_sql.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cpp" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${SCENESEER_SCHEMA_DIR}/kb.sql")

add_library(kb
  model_record.cpp
  json_lists.cpp
  oriented_box.cpp
  polygon.cpp
  scene.cpp
  scene_json.cpp
  taxonomy_file.cpp
  sqlite_db.cpp
  knowledge_base.cpp
  model_search.cpp
  priors.cpp
  taxonomy.cpp
  default_paths.cpp
  wordnet.cpp
  utf8.cpp
  texture_stb.cpp
  gltf_reader_tinygltf.cpp
  glb_writer.cpp
  raycast_embree.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cpp"
)
add_library(sceneseer::kb ALIAS kb)
target_include_directories(kb PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The build tree's paths, and the installed layout: share/sceneseer relative to bin/ (found at
# run time from the program's own location) and, for programs of their own that link the
# installed library, the configured prefix's share folder.
file(RELATIVE_PATH SCENESEER_BIN_TO_SHARE "/p/${CMAKE_INSTALL_BINDIR}" "/p/${CMAKE_INSTALL_DATADIR}/sceneseer")
target_compile_definitions(kb PRIVATE
  SCENESEER_DEFAULT_KB="${SCENESEER_DEFAULT_KB}"
  SCENESEER_DATA_DIR="${SCENESEER_DATA_DIR}"
  SCENESEER_BIN_TO_SHARE="${SCENESEER_BIN_TO_SHARE}"
  SCENESEER_INSTALL_SHARE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/sceneseer"
  SCENESEER_VERSION="${PROJECT_VERSION}")
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)
find_library(WORDNET_LIBRARY wordnet REQUIRED)
target_include_directories(kb PRIVATE ${WORDNET_INCLUDE_DIR})
target_link_libraries(kb PRIVATE ${WORDNET_LIBRARY} Threads::Threads SQLite::SQLite3 nlohmann_json::nlohmann_json
                         embree TinyGLTF::TinyGLTF PkgConfig::STB $<BUILD_INTERFACE:sceneseer_warnings>)

# The tools' shared command-line helpers (tool/dash_arguments.h), for kb, kbuild and generate.
add_library(sceneseer_tool_cli INTERFACE)
target_include_directories(sceneseer_tool_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tool)
target_link_libraries(sceneseer_tool_cli INTERFACE CLI11::CLI11)

add_executable(kb_tool tool/kb_main.cpp)
set_target_properties(kb_tool PROPERTIES OUTPUT_NAME kb RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_link_libraries(kb_tool PRIVATE kb sceneseer_tool_cli CLI11::CLI11 nlohmann_json::nlohmann_json sceneseer_warnings)
