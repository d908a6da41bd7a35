# Install rules (cmake --install BUILD [--prefix P], or cpack): the program, the
# default report templates, the documentation with the examples, and the nightly
# job's systemd units with their system user. The program needs nothing of the
# source or build tree at run time (its presets, trains and templates are compiled
# in, see cmake/SwEmbed.cmake); the templates are installed so that a user can copy
# one and edit it for `strainwatch report --template FILE`.
#
# Every destination is relative to the prefix, so that cpack, which installs with
# its own prefix (CPACK_PACKAGING_INSTALL_PREFIX, /usr), puts everything below it.
include(GNUInstallDirs)

set(SW_SYSTEMD_UNITDIR "${CMAKE_INSTALL_PREFIX}/lib/systemd/system" CACHE PATH
    "Where the systemd units go (the .deb: /usr/lib/systemd/system)")
set(SW_SYSUSERSDIR "${CMAKE_INSTALL_PREFIX}/lib/sysusers.d" CACHE PATH
    "Where the sysusers.d file of the strainwatch user goes (the .deb: /usr/lib/sysusers.d)")

# sw_install_relative(VAR PATH): PATH below the install prefix made relative to it
# (so that cpack's prefix applies), any other path kept absolute
function(sw_install_relative var path)
  string(LENGTH "${CMAKE_INSTALL_PREFIX}/" n)
  string(SUBSTRING "${path}/" 0 ${n} head)
  if(head STREQUAL "${CMAKE_INSTALL_PREFIX}/")
    file(RELATIVE_PATH rel "${CMAKE_INSTALL_PREFIX}" "${path}")
    set(${var} "${rel}" PARENT_SCOPE)
  else()
    set(${var} "${path}" PARENT_SCOPE)
  endif()
endfunction()
sw_install_relative(SW_UNITDIR_DEST "${SW_SYSTEMD_UNITDIR}")
sw_install_relative(SW_SYSUSERS_DEST "${SW_SYSUSERSDIR}")

install(TARGETS strainwatch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
        USE_SOURCE_PERMISSIONS)
file(GLOB SW_TEMPLATE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/templates/*.tmpl)
install(FILES ${SW_TEMPLATE_FILES} ${CMAKE_SOURCE_DIR}/templates/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/strainwatch/templates)

# The units run /usr/bin/strainwatch (as examples/systemd shows them); installed,
# they run the program of this prefix, decided at install time (cpack's prefix
# differs from the configured one).
install(FILES ${CMAKE_SOURCE_DIR}/examples/systemd/strainwatch.conf DESTINATION ${SW_SYSUSERS_DEST})
install(FILES ${CMAKE_SOURCE_DIR}/examples/systemd/strainwatch-nightly.timer DESTINATION ${SW_UNITDIR_DEST})
install(CODE "
  set(_dest \"${SW_UNITDIR_DEST}\")
  if(NOT IS_ABSOLUTE \"\${_dest}\")
    set(_dest \"\${CMAKE_INSTALL_PREFIX}/\${_dest}\")
  endif()
  file(READ \"${CMAKE_SOURCE_DIR}/examples/systemd/strainwatch-nightly.service\" _unit)
  string(REPLACE \"/usr/bin/strainwatch \" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/strainwatch \" _unit \"\${_unit}\")
  file(WRITE \"${CMAKE_BINARY_DIR}/strainwatch-nightly.service\" \"\${_unit}\")
  file(INSTALL DESTINATION \"\${_dest}\" TYPE FILE
       FILES \"${CMAKE_BINARY_DIR}/strainwatch-nightly.service\")
")
