# kbuild: the offline library that imports model catalogs and corpora into a KB, and the
# `kbuild` tool. Each dependency lives behind one wrapper .cpp (CGAL, OpenMesh, libzip,
# tinyobjloader); public headers name none of their types. Meshes, glTF, textures and Embree
# ray casts come from kb (kb/mesh.h, kb/gltf.h, kb/texture.h, kb/raycast.h).

find_package(PkgConfig REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)  # its own config: CGAL puts a FindOpenMesh module first
find_package(tinyobjloader REQUIRED)
# libzip-dev's CMake config needs zipcmp/zipmerge/ziptool binaries (Debian bug); use pkg-config.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)

# Catalog and mesh input/output.
set(KBUILD_IO_SOURCES
  file_source.cpp
  properties.cpp
  zip_archive.cpp
  folder_source.cpp
  obj_loader.cpp
  canonical_frame.cpp
  folder_manifest.cpp
)
# Geometry analysis.
set(KBUILD_ANALYSIS_SOURCES
  polygon_hull_cgal.cpp
  mesh_parts.cpp
  mesh_repair_steps.cpp
  mesh_repair_openmesh.cpp
  support_surfaces.cpp
  attachment.cpp
  colour_naming.cpp
  visible_colours.cpp
)
# Categories, words and the project's procedural models.
set(KBUILD_LEXICON_SOURCES

  category_mapper.cpp
  category_shapes.cpp
  model_check.cpp
  material_words.cpp
  procedural_models.cpp
)
# Scene corpora: readers into the common corpus model, and what the corpora leave out.
set(KBUILD_CORPUS_SOURCES
  corpus_geometry.cpp
  ssg_reader.cpp
  sh3d_reader.cpp
  procthor_reader.cpp
  scene_json_reader.cpp
  scene_type_inference.cpp
  support_inference.cpp
)
# The import pipeline and the KB writer.
set(KBUILD_CORE_SOURCES
  import_issue.cpp
  content_hash.cpp
  progress.cpp
  kb_lock.cpp
  kb_writer.cpp
  kb_dump.cpp
  model_import.cpp
  corpus_build.cpp
  corpus_mining.cpp
  partial_file.cpp
  partial_binary.cpp
  prior_miner.cpp
  prior_accumulator.cpp
  prior_accumulator_merge.cpp
)

add_library(kbuild
  ${KBUILD_IO_SOURCES} ${KBUILD_ANALYSIS_SOURCES} ${KBUILD_LEXICON_SOURCES} ${KBUILD_CORPUS_SOURCES}
  ${KBUILD_CORE_SOURCES})
add_library(sceneseer::kbuild ALIAS kbuild)
target_include_directories(kbuild PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(kbuild PRIVATE SCENESEER_VERSION="${PROJECT_VERSION}")
target_link_libraries(kbuild
  PUBLIC kb
  PRIVATE CGAL::CGAL OpenMeshTools OpenMeshCore tinyobjloader::tinyobjloader PkgConfig::LIBZIP
          pugixml::pugixml ZLIB::ZLIB
          nlohmann_json::nlohmann_json Threads::Threads sceneseer_warnings)

add_executable(kbuild_tool tool/kbuild_main.cpp tool/summary_json.cpp)
set_target_properties(kbuild_tool PROPERTIES OUTPUT_NAME kbuild RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_link_libraries(kbuild_tool PRIVATE kbuild kb sceneseer_tool_cli CLI11::CLI11 nlohmann_json::nlohmann_json sceneseer_warnings)

# kbuild-mpi: the build divided across MPI ranks, when CMake finds MPI (scripts/setup.sh installs
# Debian's libopenmpi-dev). mpi.h is included by kbuild/mpi/mpi_build.cpp only.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_executable(kbuild_mpi tool/kbuild_mpi_main.cpp mpi/mpi_build.cpp)
  set_target_properties(kbuild_mpi PROPERTIES OUTPUT_NAME kbuild-mpi RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  target_link_libraries(kbuild_mpi PRIVATE kbuild kb sceneseer_tool_cli CLI11::CLI11 MPI::MPI_CXX sceneseer_warnings)
endif()

# libFuzzer targets of the corpus and catalog readers (scripts/fuzz.sh; clang only).
if(SCENESEER_BUILD_FUZZER)
  foreach(fuzzer ssg_fuzzer sh3d_fuzzer procthor_fuzzer scene_json_fuzzer manifest_fuzzer obj_fuzzer)
    add_executable(${fuzzer} fuzz/${fuzzer}.cpp)
    target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${fuzzer} PRIVATE kbuild kb)
    set_target_properties(${fuzzer} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  endforeach()
endif()
