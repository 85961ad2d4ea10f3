# The page (issue 17): the HTTP server a node runs with --http, its JSON API, and the
# page itself, bundled from npm packages at build time when node and npm are present.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
cog_library(cog_web SOURCES access.cpp api.cpp stream.cpp server.cpp
  DEPS cog_sok_json cog_cli cog_actors PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
cog_test(web_test SOURCES access_test.cpp server_test.cpp DEPS cog_web TIMEOUT 120)
add_dependencies(web_test cog)  # `cog cluster init` makes the certificates of the TLS test

# The page: `npm ci` (package-lock.json) into build/web/npm and esbuild into
# build/web/page, served by the node from there (offline: nothing fetched at run time).
find_program(NPM_PROGRAM npm)
find_program(NODE_PROGRAM node)
set(COG_PAGE_DIR ${PROJECT_BINARY_DIR}/web/page)
set(COG_NPM_DIR ${PROJECT_BINARY_DIR}/web/npm)
if(NPM_PROGRAM AND NODE_PROGRAM)
  set(_stamp ${COG_NPM_DIR}/node_modules/.package-lock.json)
  add_custom_command(OUTPUT ${_stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${COG_NPM_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${COG_NPM_DIR}
    COMMAND ${NPM_PROGRAM} ci --prefix ${COG_NPM_DIR} --no-audit --no-fund --loglevel=error
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    COMMENT "npm ci: the page's packages")
  file(GLOB _page_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
  add_custom_command(OUTPUT ${COG_PAGE_DIR}/index.html
    COMMAND ${NODE_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${COG_NPM_DIR}/node_modules ${COG_PAGE_DIR}
    DEPENDS ${_stamp} ${_page_src} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs
    COMMENT "esbuild: the page into build/web/page")
  add_custom_target(cog_page ALL DEPENDS ${COG_PAGE_DIR}/index.html)
  # Browser tests: Debian's chromium driven by playwright-core against a real node.
  find_program(CHROMIUM_PROGRAM NAMES chromium chromium-browser)
  if(CHROMIUM_PROGRAM)
    add_test(NAME page_browser_test
      COMMAND ${NODE_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/tests/page_test.mjs
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set(_page_env "COG_BIN=${PROJECT_BINARY_DIR}/bin/cog;NODE_MODULES=${COG_NPM_DIR}/node_modules;CHROMIUM=${CHROMIUM_PROGRAM};COG_DOCS=${PROJECT_SOURCE_DIR}/docs;COG_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    set_tests_properties(page_browser_test PROPERTIES TIMEOUT 120 ENVIRONMENT "${_page_env}")
    # A person teaching pointing through the page: minutes, so label "slow" (make bench
    # runs it; make test leaves it out).
    add_test(NAME page_teach_test
      COMMAND ${NODE_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/tests/page_teach.mjs
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(page_teach_test PROPERTIES TIMEOUT 1500 LABELS slow ENVIRONMENT "${_page_env}")
  else()
    message(STATUS "chromium not found: the page's browser tests are left out (scripts/deps.sh installs it)")
  endif()
else()
  message(STATUS "node/npm not found: the page is not built (scripts/deps.sh installs them)")
endif()
