# Fuzz harnesses of the inputs a user or a logger controls (README, "Fuzzing").
# Every build links each harness with replay.c into fuzz_replay_<target>, and ctest
# replays the seed corpus (corpus/<target>/) and every saved crasher
# (crashers/<target>/) through it: regression tests in the release and the sanitizer
# builds. With SW_FUZZ=ON (clang) the harnesses are also linked with libFuzzer into
# fuzz_<target>, which scripts/fuzz.sh runs.
set(SW_FUZZ_TARGETS csv hdf5 yaml template mat)
foreach(t ${SW_FUZZ_TARGETS})
  add_executable(fuzz_replay_${t} fuzz_${t}.c replay.c)
  target_compile_options(fuzz_replay_${t} PRIVATE ${SW_WARNINGS})
  target_link_libraries(fuzz_replay_${t} PRIVATE swcore)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  # globbed so that a newly saved crasher reconfigures the build and is replayed
  file(GLOB crashers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${t}/*)
  if(crashers)
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${t})
  endif()
  add_test(NAME fuzz_replay_${t} COMMAND fuzz_replay_${t} ${inputs})
  if(SW_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.c)
    target_compile_options(fuzz_${t} PRIVATE ${SW_WARNINGS})
    target_link_libraries(fuzz_${t} PRIVATE swcore)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
