# pitch's own golden-path regression tests, run as a user runs them: `pitch check` on check
# files (docs/checks.md). Rewrite the goldens after an intended change with
#   pitch check tests/checks/ball_finding.yaml --update-golden
set(PITCH_CHECK_DIR ${CMAKE_BINARY_DIR}/checks)
file(MAKE_DIRECTORY ${PITCH_CHECK_DIR})
add_test(NAME check_ball_finding
         COMMAND pitch check ${CMAKE_SOURCE_DIR}/tests/checks/ball_finding.yaml --jobs 2 --quiet
                 --out ${PITCH_CHECK_DIR}/ball_finding --junit ${PITCH_CHECK_DIR}/ball_finding.xml)
set_tests_properties(check_ball_finding PROPERTIES TIMEOUT 300)
# The former GoogleTest golden paths (tests/golden/ball_finding, same areas): the unshaped task.
add_test(NAME check_ball_finding_unshaped
         COMMAND pitch check ${CMAKE_SOURCE_DIR}/tests/checks/ball_finding_unshaped.yaml --jobs 2
                 --quiet --out ${PITCH_CHECK_DIR}/ball_finding_unshaped)
set_tests_properties(check_ball_finding_unshaped PROPERTIES TIMEOUT 300)
# sarsa-lambda over unit tiles (learning/tabular_features.h): figures only, no goldens.
add_test(NAME check_ball_finding_sarsa_lambda
         COMMAND pitch check ${CMAKE_SOURCE_DIR}/tests/checks/ball_finding_sarsa_lambda.yaml
                 --jobs 2 --quiet --out ${PITCH_CHECK_DIR}/ball_finding_sarsa_lambda)
set_tests_properties(check_ball_finding_sarsa_lambda PROPERTIES TIMEOUT 300)
# The JUnit XML validated against the Ant/Jenkins schema (tests/check/junit.xsd, xmllint of
# libxml2-utils) and read back by a JUnit consumer (python3-junitparser): Debian's python3,
# where tools/install-deps.sh installs it.
add_test(NAME check_junit_xml
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/junit_test.py
                 $<TARGET_FILE:pitch> ${CMAKE_SOURCE_DIR} ${PITCH_CHECK_DIR}/junit)
set_tests_properties(check_junit_xml PROPERTIES TIMEOUT 120)
