# serve_tests: the studio (generate/serve): its pieces alone, and the HTTP API end to end
# against `generate serve` on a free port with the default KB (skipped when it is missing).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_executable(serve_tests
  serve_units_test.cpp
  api_test.cpp
  server_process.cpp
  ../kb/kb_fixture.cpp
)
target_include_directories(serve_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(serve_tests PRIVATE generate_serve generate kb GTest::gtest_main PkgConfig::TEST_HTTPLIB
                                          nlohmann_json::nlohmann_json sceneseer_warnings)
target_compile_definitions(serve_tests PRIVATE SCENESEER_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(serve_tests generate_tool)
gtest_discover_tests(serve_tests DISCOVERY_TIMEOUT 60)
