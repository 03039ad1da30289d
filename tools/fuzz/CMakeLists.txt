# libFuzzer targets (docs/reliability.md): only with clang and -DPITCH_FUZZ=ON. The whole build
# is expected to carry -fsanitize=fuzzer-no-link,address,undefined (tools/fuzz/run.sh sets it);
# the targets themselves link -fsanitize=fuzzer.

foreach(target fuzz_world_loader fuzz_table_file fuzz_run_files)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_world_loader PRIVATE pitch_worlds)
target_link_libraries(fuzz_table_file PRIVATE pitch_learning)
target_link_libraries(fuzz_run_files PRIVATE pitch_runs)

add_executable(make_table_seeds make_table_seeds.cpp)
target_link_libraries(make_table_seeds PRIVATE pitch_learning)
