# The man page strainwatch(1): man/strainwatch.1.scd rendered with scdoc into the
# build tree (part of ALL) and installed to share/man/man1.
include(GNUInstallDirs)
find_program(SW_SCDOC scdoc)
if(NOT SW_SCDOC)
  message(FATAL_ERROR
    "strainwatch needs 'scdoc' to build its man page and it was not found.\n"
    "On Debian 12 install it with:  apt-get install scdoc\n"
    "or run scripts/setup.sh, which installs every package the project needs.")
endif()
set(SW_MAN_SRC ${CMAKE_CURRENT_SOURCE_DIR}/strainwatch.1.scd)
set(SW_MAN_OUT ${CMAKE_CURRENT_BINARY_DIR}/strainwatch.1)
add_custom_command(
  OUTPUT ${SW_MAN_OUT}
  COMMAND ${SW_SCDOC} < ${SW_MAN_SRC} > ${SW_MAN_OUT}
  DEPENDS ${SW_MAN_SRC}
  COMMENT "Building the man page strainwatch.1 with scdoc")
add_custom_target(man ALL DEPENDS ${SW_MAN_OUT})
install(FILES ${SW_MAN_OUT} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
