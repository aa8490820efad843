# One GoogleTest binary per library. Tests that need ../shared or the Debian catalogs print
# SKIPPED with the reason when those are absent.
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
include(GoogleTest)

set(SCENESEER_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Shared corpora (optional)")

# kb's own code: the KB reader, model search, the taxonomy and its file, WordNet.
add_executable(kb_tests
  kb/knowledge_base_test.cpp
  kb/model_search_test.cpp
  kb/taxonomy_test.cpp
  kb/polygon_test.cpp
  kb/scene_json_test.cpp
  kb/gltf_test.cpp
  kb/raycast_test.cpp
  kb/taxonomy_file_test.cpp
  kb/wordnet_test.cpp
  kb/kb_fixture.cpp
)
target_include_directories(kb_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kb_tests PRIVATE kb GTest::gtest_main nlohmann_json::nlohmann_json sceneseer_warnings)
target_compile_definitions(kb_tests PRIVATE SCENESEER_SCHEMA_DIR="${SCENESEER_SCHEMA_DIR}"
                                           SCENESEER_DATA_DIR="${SCENESEER_DATA_DIR}")
gtest_discover_tests(kb_tests DISCOVERY_TIMEOUT 60)

set(KBUILD_IO_TESTS
  kbuild/properties_test.cpp
  kbuild/obj_loader_test.cpp
  kbuild/canonical_frame_test.cpp
  kbuild/glb_writer_test.cpp
  kbuild/folder_manifest_test.cpp
)
set(KBUILD_ANALYSIS_TESTS
  kbuild/raycast_test.cpp
  kbuild/mesh_repair_test.cpp
  kbuild/polygon_hull_test.cpp
  kbuild/support_surfaces_test.cpp
  kbuild/attachment_test.cpp
  kbuild/colour_naming_test.cpp
)
set(KBUILD_LEXICON_TESTS
  kbuild/category_mapper_test.cpp
  kbuild/category_shapes_test.cpp
  kbuild/material_words_test.cpp
  kbuild/procedural_models_test.cpp
)
set(KBUILD_CORPUS_TESTS
  kbuild/ssg_reader_test.cpp
  kbuild/sh3d_reader_test.cpp
  kbuild/procthor_reader_test.cpp
  kbuild/scene_json_reader_test.cpp
  kbuild/scene_type_inference_test.cpp
  kbuild/support_inference_test.cpp
)
set(KBUILD_CORE_TESTS
  kbuild/kb_writer_test.cpp
  kbuild/model_import_test.cpp
  kbuild/tools_test.cpp
  kbuild/cli_test.cpp
  kbuild/priors_test.cpp
  kbuild/corpus_build_test.cpp
  kbuild/prior_accumulator_test.cpp
  kbuild/build_determinism_test.cpp
  kbuild/model_check_test.cpp
)
add_executable(kbuild_tests
  ${KBUILD_IO_TESTS} ${KBUILD_ANALYSIS_TESTS} ${KBUILD_LEXICON_TESTS} ${KBUILD_CORPUS_TESTS}
  ${KBUILD_CORE_TESTS}
  kbuild/test_meshes.cpp kbuild/sh3f_fixture.cpp kb/kb_fixture.cpp)
target_include_directories(kbuild_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(ZLIB REQUIRED)
target_link_libraries(kbuild_tests PRIVATE kbuild kb GTest::gtest_main PkgConfig::LIBZIP ZLIB::ZLIB nlohmann_json::nlohmann_json sceneseer_warnings)
add_dependencies(kbuild_tests kbuild_tool kb_tool)
target_compile_definitions(kbuild_tests PRIVATE
  SCENESEER_DATA_DIR="${SCENESEER_DATA_DIR}"
  SCENESEER_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  SCENESEER_SHARED_DIR="${SCENESEER_SHARED_DIR}")
gtest_discover_tests(kbuild_tests DISCOVERY_TIMEOUT 60)

# kbuild-mpi on 2 ranks equals the single-process build (needs MPI at build time and the default KB).
if(TARGET kbuild_mpi)
  add_test(NAME KbuildMpi.TwoRanksGiveTheSingleProcessKb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kbuild/mpi_build_test.sh ${CMAKE_BINARY_DIR}/bin/kbuild
                   ${CMAKE_BINARY_DIR}/bin/kbuild-mpi ${MPIEXEC_EXECUTABLE} ${SCENESEER_DEFAULT_KB})
  set_tests_properties(KbuildMpi.TwoRanksGiveTheSingleProcessKb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

add_subdirectory(generate)
add_subdirectory(serve)

# The studio in Debian's chromium, driven by playwright-core from the page's npm packages
# (tests/browser/studio_test.mjs); needs the page built and the default KB (skipped otherwise).
if(SCENESEER_STUDIO_PAGE_BUILT AND EXISTS /usr/bin/chromium)
  find_program(SCENESEER_NODE_FOR_TESTS node)
  add_test(NAME StudioBrowser.DescribeClickEditUndoScreenshot
           COMMAND ${SCENESEER_NODE_FOR_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/browser/studio_test.mjs
                   --generate ${CMAKE_BINARY_DIR}/bin/generate --kb ${SCENESEER_DEFAULT_KB}
                   --modules ${SCENESEER_STUDIO_NODE_MODULES} --out ${CMAKE_BINARY_DIR}/studio-shots)
  set_tests_properties(StudioBrowser.DescribeClickEditUndoScreenshot PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
# The scene GLB through the Khronos glTF validator (npm gltf-validator): 0 errors, 0 warnings.
if(SCENESEER_STUDIO_PAGE_BUILT)
  add_test(NAME SceneGlb.PassesTheKhronosValidator
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/validate_scene_glb.sh ${CMAKE_BINARY_DIR}/bin/generate
                   ${SCENESEER_DEFAULT_KB} ${SCENESEER_STUDIO_NODE_MODULES})
  set_tests_properties(SceneGlb.PassesTheKhronosValidator PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# Install into a temporary prefix, run the installed tools, build a consumer project against
# it (find_package(SceneSeer), SceneSeer::kb, and pkg-config's sceneseer-kb).
add_test(NAME Install.ConsumerBuildsAgainstTheInstalledPrefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install-test ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_FLAGS}"
                 "${CMAKE_EXE_LINKER_FLAGS}" ${PROJECT_VERSION} ${SCENESEER_DEFAULT_KB})
set_tests_properties(Install.ConsumerBuildsAgainstTheInstalledPrefix PROPERTIES TIMEOUT 300)
