# The replay page of `trispace view`: three.js and esbuild from npm (pinned by package-lock.json),
# installed into the build tree by `npm ci` and bundled into one offline HTML template,
# BUILD/viewer/viewer.html, which the CLI finds beside itself. Needs node and npm
# (scripts/install-deps.sh installs them); without them the page is skipped with a message.
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
if(NOT NODE_EXECUTABLE OR NOT NPM_EXECUTABLE)
  message(STATUS "viewer: node or npm not found; `trispace view` has no page (scripts/install-deps.sh installs them)")
  return()
endif()

set(VIEWER_OUT ${CMAKE_CURRENT_BINARY_DIR})
set(VIEWER_MODULES ${VIEWER_OUT}/node_modules)
add_custom_command(OUTPUT ${VIEWER_OUT}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${VIEWER_OUT}
  # No install scripts: esbuild's only checks its binary, which its JS API finds without it.
  # --prefer-offline: npm's cache first, so a rebuild needs no network.
  COMMAND ${NPM_EXECUTABLE} ci --ignore-scripts --prefer-offline --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${VIEWER_OUT}/npm-ci.stamp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${VIEWER_OUT}
  COMMENT "viewer: npm ci (three.js, esbuild, playwright-core)"
  VERBATIM)
add_custom_command(OUTPUT ${VIEWER_OUT}/viewer.html
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${VIEWER_OUT}/viewer.html ${VIEWER_MODULES}
  DEPENDS ${VIEWER_OUT}/npm-ci.stamp ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${CMAKE_CURRENT_SOURCE_DIR}/src/main.js
          ${CMAKE_CURRENT_SOURCE_DIR}/src/page.html
  COMMENT "viewer: bundling the replay page"
  VERBATIM)
add_custom_target(trispace_viewer ALL DEPENDS ${VIEWER_OUT}/viewer.html)

# The page in a real browser: Debian's chromium, headless, driven by playwright-core.
if(TRISPACE_BUILD_TESTS)
  find_program(CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
  if(CHROMIUM_EXECUTABLE)
    add_test(NAME viewer.browser
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/browser_test.mjs)
    set_tests_properties(viewer.browser PROPERTIES TIMEOUT 600 ENVIRONMENT
      "TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRISPACE_CLI=$<TARGET_FILE:trispace_cli>;TRISPACE_VIEWER_NODE_MODULES=${VIEWER_MODULES};TRISPACE_CHROMIUM=${CHROMIUM_EXECUTABLE};TRISPACE_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/browser_test")
  else()
    message(STATUS "viewer: chromium not found; the browser tests are not registered (apt-get install chromium)")
  endif()
endif()
