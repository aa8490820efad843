# Benchmarks: tools that print medians over repeated runs (machines here are noisy).
add_executable(bench_model_import bench_model_import.cpp)
target_link_libraries(bench_model_import PRIVATE kbuild kb sceneseer_warnings)
set_target_properties(bench_model_import PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_executable(bench_kb_build bench_kb_build.cpp)
target_link_libraries(bench_kb_build PRIVATE kbuild kb sceneseer_warnings)
set_target_properties(bench_kb_build PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

find_package(benchmark REQUIRED)
add_executable(bench_parser bench_parser.cpp)
target_link_libraries(bench_parser PRIVATE generate kb benchmark::benchmark sceneseer_warnings)
set_target_properties(bench_parser PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_executable(bench_generate bench_generate.cpp)
target_link_libraries(bench_generate PRIVATE generate kb sceneseer_warnings)
set_target_properties(bench_generate PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_executable(bench_edit bench_edit.cpp)
target_link_libraries(bench_edit PRIVATE generate kb benchmark::benchmark sceneseer_warnings)
set_target_properties(bench_edit PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_executable(bench_relpos bench_relpos.cpp)
target_link_libraries(bench_relpos PRIVATE generate kb sceneseer_warnings)
set_target_properties(bench_relpos PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
# The studio under load: N sessions issuing commands to a `generate serve` child over loopback.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BENCH_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_executable(bench_studio_load bench_studio_load.cpp ../tests/serve/server_process.cpp)
target_include_directories(bench_studio_load PRIVATE ${CMAKE_SOURCE_DIR}/tests/serve)
target_link_libraries(bench_studio_load PRIVATE kb PkgConfig::BENCH_HTTPLIB nlohmann_json::nlohmann_json Threads::Threads sceneseer_warnings)
target_compile_definitions(bench_studio_load PRIVATE SCENESEER_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
set_target_properties(bench_studio_load PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_dependencies(bench_studio_load generate_tool)
