# install() rules: the tools, the libraries with their public headers, the schema, the curated
# data and (when npm built it) the studio page, plus the exported CMake package SceneSeer and
# the pkg-config file sceneseer-kb.pc. Included by the root CMakeLists.txt after the
# libraries. Layout under the prefix (GNUInstallDirs):
#   bin/            generate, kbuild, kb, kbuild-mpi (when MPI was found)
#   lib/            libsceneseer_kb.a, libsceneseer_kbuild.a, libsceneseer_generate.a, libsceneseer_serve.a
#   include/        kb/, kbuild/, generate/ (and generate/serve/)
#   share/sceneseer data/, schema/, studio/ (the tools find them from their own location)
#   lib/cmake/SceneSeer, lib/pkgconfig/sceneseer-kb.pc
# Only kb is exported as a CMake target (SceneSeer::kb): its dependencies are SQLite, WordNet
# and the threads library. kbuild and generate are installed as archives and headers but not
# exported, since their private dependencies (CGAL, Embree, OpenMesh, Link Grammar,
# pkg-config modules) would all have to be found again by every consumer.
include(CMakePackageConfigHelpers)

# Installed archives get a project prefix: a bare libkb.a in /usr/local/lib would clash.
set_target_properties(kb PROPERTIES OUTPUT_NAME sceneseer_kb EXPORT_NAME kb)
set_target_properties(kbuild PROPERTIES OUTPUT_NAME sceneseer_kbuild)
set_target_properties(generate PROPERTIES OUTPUT_NAME sceneseer_generate)
set_target_properties(generate_serve PROPERTIES OUTPUT_NAME sceneseer_serve)
# Consumers compile the headers as C++20, as the project does.
target_compile_features(kb PUBLIC cxx_std_20)

set(SCENESEER_TOOLS generate_tool kbuild_tool kb_tool)
if(TARGET kbuild_mpi)
  list(APPEND SCENESEER_TOOLS kbuild_mpi)
endif()
install(TARGETS ${SCENESEER_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS kb EXPORT SceneSeerTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS kbuild generate generate_serve
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/kb/include/kb ${PROJECT_SOURCE_DIR}/kbuild/include/kbuild
                  ${PROJECT_SOURCE_DIR}/generate/include/generate
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/generate/serve/include/generate/serve
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/generate)

set(SCENESEER_INSTALL_SHARE ${CMAKE_INSTALL_DATADIR}/sceneseer)
install(DIRECTORY ${SCENESEER_DATA_DIR}/ DESTINATION ${SCENESEER_INSTALL_SHARE}/data)
install(DIRECTORY ${SCENESEER_SCHEMA_DIR}/ DESTINATION ${SCENESEER_INSTALL_SHARE}/schema)
if(SCENESEER_STUDIO_PAGE_BUILT)
  # Built by the studio_page target; OPTIONAL so that a tree built without it still installs.
  install(DIRECTORY ${SCENESEER_STUDIO_PAGE_DIR}/ DESTINATION ${SCENESEER_INSTALL_SHARE}/studio OPTIONAL)
endif()

# The CMake package: find_package(SceneSeer) gives SceneSeer::kb.
set(SCENESEER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/SceneSeer)
install(EXPORT SceneSeerTargets NAMESPACE SceneSeer:: DESTINATION ${SCENESEER_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SceneSeerConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/SceneSeerConfig.cmake
  INSTALL_DESTINATION ${SCENESEER_CMAKE_DIR}
  PATH_VARS SCENESEER_INSTALL_SHARE CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/SceneSeerConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/SceneSeerConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/SceneSeerConfigVersion.cmake
        DESTINATION ${SCENESEER_CMAKE_DIR})

# pkg-config: relocatable (paths from the .pc file's own folder); the archive is static, so
# its dependencies are listed in Libs and Requires.
file(RELATIVE_PATH SCENESEER_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${PROJECT_SOURCE_DIR}/cmake/sceneseer-kb.pc.in ${PROJECT_BINARY_DIR}/cmake/sceneseer-kb.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/sceneseer-kb.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
