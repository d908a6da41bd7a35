# Translations (issue 23; README "Translating", docs/architecture.md "Languages").
# The messages marked in the C sources (sw_tr, sw_trc, sw_trn, SW_N_, sw_msg) and the
# words of the design-code catalogue (assets/codes, which xgettext cannot read: a .pot
# fragment made from it by cmake/SwPotAssets.cmake) are extracted into
# po/strainwatch.pot by `cmake --build build --target pot`; every po/<lang>.po is
# compiled by msgfmt into the build tree's locale/<lang>/LC_MESSAGES/strainwatch.mo
# (found at run time beside the program, sw_locale_dir) and installed to
# share/locale/<lang>/LC_MESSAGES/. A new language is a new po/<lang>.po: nothing else.
include(GNUInstallDirs)
find_program(SW_XGETTEXT xgettext)
find_program(SW_MSGFMT msgfmt)
find_program(SW_MSGCAT msgcat)
find_program(SW_MSGMERGE msgmerge)
if(NOT SW_XGETTEXT OR NOT SW_MSGFMT OR NOT SW_MSGCAT OR NOT SW_MSGMERGE)
  message(FATAL_ERROR
    "strainwatch needs GNU gettext's tools (xgettext, msgfmt, msgcat, msgmerge).\n"
    "On Debian 12 install them with:  apt-get install gettext\n"
    "or run scripts/setup.sh, which installs every package the project needs.")
endif()

# the installed catalogues, and where they lie relative to the installed program
target_compile_definitions(sw_core PRIVATE SW_LOCALEDIR="${CMAKE_INSTALL_FULL_LOCALEDIR}")
file(RELATIVE_PATH _sw_bin_to_locale "/p/${CMAKE_INSTALL_BINDIR}" "/p/${CMAKE_INSTALL_LOCALEDIR}")
target_compile_definitions(sw_core PRIVATE SW_LOCALEDIR_FROM_BIN="${_sw_bin_to_locale}")

# The keywords: the report's translations (sw_tr:2 and friends), the messages on
# stderr (sw_msg; the formats of sw_fail, sw_fail_prefix, sw_log, the cli's
# cli_usage_error and the modules' own wrappers of sw_fail: validate.c's bad,
# record_read.c's perr, mat.c's vfail, hdf5.c's wfail, pl_run.c's run_error, which
# pass their format through sw_msg), strings marked for a later lookup (SW_N_).
set(SW_XGETTEXT_ARGS
  --language=C --from-code=UTF-8 --add-comments=TRANSLATORS: --sort-by-file
  --package-name=strainwatch --package-version=${PROJECT_VERSION}
  --msgid-bugs-address=https://github.com/strainwatch/strainwatch/issues
  --keyword=sw_tr:2 --flag=sw_tr:2:pass-c-format
  --keyword=sw_trc:2c,3 --flag=sw_trc:3:pass-c-format
  --keyword=sw_trn:2,3 --flag=sw_trn:2:pass-c-format --flag=sw_trn:3:pass-c-format
  --keyword=sw_msg --flag=sw_msg:1:pass-c-format
  --keyword=SW_N_ --keyword=SW_NC_:1c,2
  --keyword=sw_fail:3 --flag=sw_fail:3:c-format
  --keyword=sw_fail_prefix:2 --flag=sw_fail_prefix:2:c-format
  --keyword=sw_log:3 --flag=sw_log:3:c-format
  --keyword=cli_usage_error:3 --flag=cli_usage_error:3:c-format
  --keyword=demo_step:3 --flag=demo_step:3:c-format
  --keyword=bad:3 --flag=bad:3:c-format --keyword=perr:4 --flag=perr:4:c-format
  --keyword=vfail:3 --flag=vfail:3:c-format --keyword=wfail:4 --flag=wfail:4:c-format
  --keyword=run_error:3 --flag=run_error:3:c-format
  --flag=snprintf:3:c-format --flag=reason:3:c-format)
file(GLOB_RECURSE SW_POT_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}
     ${CMAKE_SOURCE_DIR}/src/*.c ${CMAKE_SOURCE_DIR}/src/*.h)
list(SORT SW_POT_SOURCES)
set(SW_POT ${CMAKE_SOURCE_DIR}/po/strainwatch.pot)
set(SW_POT_CODE ${CMAKE_BINARY_DIR}/po/code.pot)
set(SW_POT_ASSETS ${CMAKE_BINARY_DIR}/po/assets.pot)
# the fresh extraction into the build tree (the unmarked-string test compares it),
# then po/strainwatch.pot rewritten from it by the `pot` target
add_custom_command(
  OUTPUT ${SW_POT_CODE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/po
  COMMAND ${SW_XGETTEXT} ${SW_XGETTEXT_ARGS} -o ${SW_POT_CODE} ${SW_POT_SOURCES}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  DEPENDS ${SW_POT_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/SwI18n.cmake
  COMMENT "Extracting the marked messages (xgettext)" VERBATIM)
file(GLOB SW_POT_ASSET_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/codes/design-codes.yaml
     ${CMAKE_SOURCE_DIR}/templates/default-en.tmpl
)
list(SORT SW_POT_ASSET_FILES)
string(REPLACE ";" "|" _sw_pot_asset_list "${SW_POT_ASSET_FILES}")
add_custom_command(
  OUTPUT ${SW_POT_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SW_POT_ASSETS} -DROOT=${CMAKE_SOURCE_DIR}
          "-DFILES=${_sw_pot_asset_list}" -P ${CMAKE_SOURCE_DIR}/cmake/SwPotAssets.cmake
  DEPENDS ${SW_POT_ASSET_FILES} ${CMAKE_SOURCE_DIR}/cmake/SwPotAssets.cmake
  COMMENT "Extracting the words of the design codes and the default template" VERBATIM)
add_custom_target(pot
  COMMAND ${SW_MSGCAT} --use-first --sort-by-file -o ${SW_POT}.tmp ${CMAKE_SOURCE_DIR}/po/header.pot
          ${SW_POT_CODE} ${SW_POT_ASSETS}
  COMMAND ${CMAKE_COMMAND} -E rename ${SW_POT}.tmp ${SW_POT}
  DEPENDS ${SW_POT_CODE} ${SW_POT_ASSETS} ${CMAKE_SOURCE_DIR}/po/header.pot
  COMMENT "Writing po/strainwatch.pot" VERBATIM)
add_custom_target(pot-fresh ALL DEPENDS ${SW_POT_CODE} ${SW_POT_ASSETS})
# the catalogues merged with the .pot (translators' step; the .po files are committed)
file(GLOB SW_PO_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/po/*.po)
list(SORT SW_PO_FILES)
add_custom_target(update-po DEPENDS pot)
foreach(po ${SW_PO_FILES})
  add_custom_command(TARGET update-po POST_BUILD
    COMMAND ${SW_MSGMERGE} --quiet --update --backup=none --no-fuzzy-matching ${po} ${SW_POT} VERBATIM)
endforeach()

set(SW_MO_FILES "")
foreach(po ${SW_PO_FILES})
  get_filename_component(lang ${po} NAME_WE)
  set(dir ${CMAKE_BINARY_DIR}/locale/${lang}/LC_MESSAGES)
  add_custom_command(
    OUTPUT ${dir}/strainwatch.mo
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND ${SW_MSGFMT} --check -o ${dir}/strainwatch.mo ${po}
    DEPENDS ${po}
    COMMENT "Compiling the ${lang} catalogue (msgfmt)" VERBATIM)
  list(APPEND SW_MO_FILES ${dir}/strainwatch.mo)
  install(FILES ${dir}/strainwatch.mo DESTINATION ${CMAKE_INSTALL_LOCALEDIR}/${lang}/LC_MESSAGES)
endforeach()
add_custom_target(translations ALL DEPENDS ${SW_MO_FILES})
