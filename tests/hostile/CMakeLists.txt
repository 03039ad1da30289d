# The hostile-input corpus (docs/reliability.md): every case of tests/hostile/cases replayed
# against the real `pitch` binary by run_hostile.py (Debian's python3, standard library only).
add_test(NAME hostile_corpus
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_hostile.py
                 --pitch $<TARGET_FILE:pitch>)
# Cases run 4 at a time with a 20 s hang limit each (2 s while marked xfail).
set_tests_properties(hostile_corpus PROPERTIES TIMEOUT 600 LABELS hostile)
