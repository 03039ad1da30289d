# libFuzzer targets (docs/reliability.md): only with clang and -DPITCH_FUZZ=ON. The whole build
# is expected to carry -fsanitize=fuzzer-no-link,address,undefined (tools/fuzz/run.sh sets it);
# the targets themselves link -fsanitize=fuzzer.

set(PITCH_FUZZ_TARGETS fuzz_world_loader fuzz_table_file fuzz_run_files fuzz_checkpoint
                       fuzz_summary fuzz_metrics fuzz_weights_file)
foreach(target ${PITCH_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE PITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_world_loader PRIVATE pitch_worlds)
target_link_libraries(fuzz_table_file PRIVATE pitch_learning)
target_link_libraries(fuzz_weights_file PRIVATE pitch_learning)
target_link_libraries(fuzz_run_files PRIVATE pitch_runs)
target_link_libraries(fuzz_checkpoint PRIVATE pitch_runs)
# The report's readers without its renderer (no OSMesa in the sanitizer build).
foreach(target fuzz_summary fuzz_metrics)
  target_sources(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tools/report/report_data.cpp
                                   ${CMAKE_SOURCE_DIR}/tools/stats/stats.cpp)
  target_link_libraries(${target} PRIVATE pitch_runs Boost::headers)
endforeach()

add_executable(make_table_seeds make_table_seeds.cpp)
target_link_libraries(make_table_seeds PRIVATE pitch_learning)
add_executable(make_checkpoint_seeds make_checkpoint_seeds.cpp)
target_include_directories(make_checkpoint_seeds PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(make_checkpoint_seeds PRIVATE PITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(make_checkpoint_seeds PRIVATE pitch_runs)
add_executable(make_weights_seeds make_weights_seeds.cpp)
target_include_directories(make_weights_seeds PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(make_weights_seeds PRIVATE pitch_learning)
