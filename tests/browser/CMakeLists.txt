# Browser tests (tests/browser/README.md): replay.html and report.html in a real headless
# Chromium (Debian's chromium), driven by playwright-core from the npm registry (no browser
# download), installed into the build tree by the browser_npm fixture from package-lock.json.
find_program(PITCH_CHROMIUM NAMES chromium chromium-browser)
find_program(PITCH_NODE NAMES node nodejs)
find_program(PITCH_NPM NAMES npm)
set(node_dir ${CMAKE_CURRENT_BINARY_DIR}/node)
set(runs_dir ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(shots_dir ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
if(NOT PITCH_CHROMIUM OR NOT PITCH_NODE OR NOT PITCH_NPM)
  # Not skipped in silence: tools/install-deps.sh installs chromium, nodejs and npm.
  add_test(NAME browser_tests_unavailable
           COMMAND sh -c "echo 'chromium, node or npm missing: run tools/install-deps.sh'; exit 1")
  message(WARNING "browser tests: chromium (${PITCH_CHROMIUM}), node (${PITCH_NODE}) or npm "
                  "(${PITCH_NPM}) missing; run tools/install-deps.sh")
  return()
endif()
configure_file(package.json ${node_dir}/package.json COPYONLY)
configure_file(package-lock.json ${node_dir}/package-lock.json COPYONLY)

add_test(NAME browser_npm_install
         COMMAND ${PITCH_NPM} ci --no-audit --no-fund --loglevel=error
         WORKING_DIRECTORY ${node_dir})
set_tests_properties(browser_npm_install PROPERTIES FIXTURES_SETUP browser_npm TIMEOUT 300)

add_test(NAME browser_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_runs.sh $<TARGET_FILE:pitch> ${runs_dir})
set_tests_properties(browser_runs PROPERTIES FIXTURES_SETUP browser_runs TIMEOUT 600)

# The replay page of a run with hostile text in its title (hostile.test.js).
add_executable(hostile_replay hostile_replay.cpp)
target_link_libraries(hostile_replay PRIVATE pitch::report)

foreach(name replay report hostile)
  add_test(NAME browser_${name}
           COMMAND ${PITCH_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/${name}.test.js)
  set_tests_properties(browser_${name} PROPERTIES
    FIXTURES_REQUIRED "browser_npm;browser_runs"
    TIMEOUT 600
    ENVIRONMENT "NODE_PATH=${node_dir}/node_modules;PITCH_CHROMIUM=${PITCH_CHROMIUM};PITCH_BROWSER_RUNS=${runs_dir};PITCH_BROWSER_SHOTS=${shots_dir};PITCH_HOSTILE_REPLAY=$<TARGET_FILE:hostile_replay>")
endforeach()
