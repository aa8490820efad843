# generate_serve: the studio's HTTP API (docs/api.md) over the editor's sessions and journals.
# cpp-httplib (Debian's libcpp-httplib-dev) stays inside http_server_httplib.cpp, nlohmann_json
# inside the .cpp files; the public headers name neither.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(generate_serve
  static_files.cpp
  rate_limiter.cpp
  scene_ids.cpp
  engines.cpp
  scene_store.cpp
  studio_api.cpp
  api_scenes.cpp
  api_kb.cpp
  http_server_httplib.cpp
)
add_library(sceneseer::serve ALIAS generate_serve)
target_include_directories(generate_serve PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(generate_serve PUBLIC generate kb
                                     PRIVATE PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json Threads::Threads sceneseer_warnings)

# The page: three.js and its addons from npm (package-lock.json pins them), bundled by esbuild
# into ${SCENESEER_STUDIO_PAGE_DIR} at build time, so the page needs no network when it runs.
# node_modules/ stays in page/ (git-ignored). Without npm the server still serves the API and
# says the page was not built.
set(SCENESEER_STUDIO_PAGE_DIR "${CMAKE_BINARY_DIR}/studio" CACHE PATH "Where the studio page is built")
option(SCENESEER_BUILD_STUDIO_PAGE "Build the studio page with npm (needs Node.js and npm)" ON)
find_program(SCENESEER_NPM npm)
find_program(SCENESEER_NODE node)
set(SCENESEER_STUDIO_PAGE_BUILT OFF CACHE INTERNAL "The studio page is built")
if(SCENESEER_BUILD_STUDIO_PAGE AND SCENESEER_NPM AND SCENESEER_NODE)
  set(page "${CMAKE_CURRENT_SOURCE_DIR}/page")
  set(stamp "${page}/node_modules/.package-lock.json")
  add_custom_command(OUTPUT "${stamp}"
    COMMAND "${SCENESEER_NPM}" ci --no-audit --no-fund --ignore-scripts --loglevel=error
    WORKING_DIRECTORY "${page}"
    DEPENDS "${page}/package.json" "${page}/package-lock.json"
    COMMENT "npm ci: the studio page's packages (three.js, esbuild, playwright-core, gltf-validator)")
  file(GLOB page_sources CONFIGURE_DEPENDS "${page}/src/*" "${page}/build.mjs")
  add_custom_command(OUTPUT "${SCENESEER_STUDIO_PAGE_DIR}/index.html"
    COMMAND "${SCENESEER_NODE}" build.mjs "${SCENESEER_STUDIO_PAGE_DIR}"
    WORKING_DIRECTORY "${page}"
    DEPENDS "${stamp}" ${page_sources}
    COMMENT "esbuild: the studio page into ${SCENESEER_STUDIO_PAGE_DIR}")
  add_custom_target(studio_page ALL DEPENDS "${SCENESEER_STUDIO_PAGE_DIR}/index.html")
  set(SCENESEER_STUDIO_PAGE_BUILT ON CACHE INTERNAL "The studio page is built")
  set(SCENESEER_STUDIO_NODE_MODULES "${page}/node_modules" CACHE INTERNAL "The page's npm packages")
else()
  message(STATUS "studio page: not built (SCENESEER_BUILD_STUDIO_PAGE=${SCENESEER_BUILD_STUDIO_PAGE}, npm: ${SCENESEER_NPM}, node: ${SCENESEER_NODE})")
endif()
