# Every tests/test_*.c is a test program linked with the static library; every
# tests/cli/*.sh is a shell test given the path of the strainwatch binary.
# Every test sees the same fonts, whatever else the machine has (fonts.conf).
set(SW_TEST_FONTS "FONTCONFIG_FILE=${CMAKE_CURRENT_SOURCE_DIR}/fonts.conf")
file(GLOB SW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${SW_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${SW_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE swcore)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "SW_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data;SW_BIN=$<TARGET_FILE:strainwatch>;${SW_TEST_FONTS}")
endforeach()

file(GLOB SW_SHELL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
# Two statistical acceptance tests run in the release build only: their paths run
# under the sanitizers elsewhere (simulate, ingest, calibrate and assess with a zone
# found and the strain-mode index with and without a calibration in assess.sh; several
# zones in test_locate and test_calibrate), and their statistics need the release
# build's speed (under SW_QUICK they took a ninth of the sanitizer stage)
set(SW_RELEASE_ONLY_TESTS acceptance acceptance_beta)
foreach(script ${SW_SHELL_TESTS})
  get_filename_component(name ${script} NAME_WE)
  if(SW_SANITIZE AND name IN_LIST SW_RELEASE_ONLY_TESTS)
    continue()
  endif()
  add_test(NAME cli_${name} COMMAND sh ${script} $<TARGET_FILE:strainwatch> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  # the sanitizer build runs the long end-to-end tests on a subset (SW_QUICK)
  if(SW_SANITIZE)
    set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT "SW_QUICK=1;${SW_TEST_FONTS}")
  else()
    set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT "${SW_TEST_FONTS}")
  endif()
endforeach()
# runs two seeds at a time: it takes both processors of a ctest -j2, so it runs alone
set_tests_properties(cli_acceptance_gauge_fault PROPERTIES PROCESSORS 2)

add_subdirectory(fuzz)
