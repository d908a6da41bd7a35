# strainwatch — condition assessment of high-speed railway bridges from train-induced strain.
cmake_minimum_required(VERSION 3.25)
project(strainwatch VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SW_WERROR "Treat warnings as errors (scripts/test.sh and CI switch it on; off for users and packagers)" OFF)
option(SW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SW_FUZZ "Also build the libFuzzer harnesses of tests/fuzz (clang; with ASan and UBSan)" OFF)

# The project's warning set; -ffp-contract=off keeps floating-point results identical
# across optimisation levels (deterministic output).
set(SW_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wstrict-prototypes
                -Wmissing-prototypes)
if(SW_WERROR)
  list(APPEND SW_WARNINGS -Werror)
endif()
add_compile_options(-ffp-contract=off)
# POSIX.1-2008 interfaces (lstat, fsync, getpid, open_memstream) under -std=c17
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(SW_SANITIZE)
  # -O1, as AddressSanitizer's documentation advises: the sanitizer suite runs in about
  # half the time of -O0 (test_locate 37 -> 18 s of CPU) and still sees every access
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SW_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SW_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_C_COMPILER=clang")
  endif()
  # everything instrumented for coverage; the harnesses add libFuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies: every library of the whole program, found at configure time ----
find_package(PkgConfig REQUIRED)
include(cmake/SwDeps.cmake)
sw_require(CAIRO      cairo        libcairo2-dev)
sw_require(CAIRO_PDF  cairo-pdf    libcairo2-dev)
sw_require(CAIRO_PNG  cairo-png    libcairo2-dev)
sw_require(CAIRO_SVG  cairo-svg    libcairo2-dev)
sw_require(PANGOCAIRO pangocairo   libpango1.0-dev)
sw_require(OSMESA     osmesa       libosmesa6-dev)
sw_require(PNG        libpng       libpng-dev)
sw_require(FFTW       fftw3        libfftw3-dev)
sw_require(NLOPT      nlopt        libnlopt-dev)
sw_require(CYAML      libcyaml     libcyaml-dev)
sw_require(YAML       yaml-0.1     libyaml-dev)
sw_require(SQLITE     sqlite3      libsqlite3-dev)
sw_require(JANSSON    jansson      libjansson-dev)
sw_require(HDF5       hdf5         libhdf5-dev)
sw_require(MATIO      matio        libmatio-dev)
sw_require(LAPACKE    lapacke      liblapacke-dev)
sw_require(LAPACK     lapack       liblapack-dev)
sw_require(GLIB       glib-2.0     libglib2.0-dev)
sw_require(CRYPTO     libcrypto    libssl-dev)
find_library(SW_LIBM m REQUIRED)
find_package(Threads REQUIRED)

# ---- assets compiled into the binary (presets, trains, design codes, the built-in
# report templates; these are named "templates/<file>") ----
file(GLOB_RECURSE SW_ASSET_FILES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/assets/*.yaml ${CMAKE_SOURCE_DIR}/assets/*.csv
     ${CMAKE_SOURCE_DIR}/templates/*.tmpl)
list(SORT SW_ASSET_FILES)
string(REPLACE ";" "|" SW_ASSET_LIST "${SW_ASSET_FILES}")
set(SW_ASSETS_C ${CMAKE_BINARY_DIR}/generated/sw_assets_data.c)
add_custom_command(
  OUTPUT ${SW_ASSETS_C}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SW_ASSETS_C} -DROOT=${CMAKE_SOURCE_DIR}/assets
          -DTEMPLATES=${CMAKE_SOURCE_DIR}/templates
          "-DFILES=${SW_ASSET_LIST}" -P ${CMAKE_SOURCE_DIR}/cmake/SwEmbed.cmake
  DEPENDS ${SW_ASSET_FILES} ${CMAKE_SOURCE_DIR}/cmake/SwEmbed.cmake
  COMMENT "Embedding assets" VERBATIM)

# ---- the modules: a static library each, sw_<module> ----
# A module's public header is src/<module>/include/sw_<module>.h; everything else in
# src/<module>/ is private to it. SW_USES_<module> are the modules it may use (the
# layering of docs/architecture.md): linking them is what puts their public headers
# on its include path, so an include against the layering does not compile.
# SW_LIBS_<module> are the Debian libraries it calls.
set(SW_MODULES core config model sim io signal assess plot render report pipeline)
set(SW_USES_core)
set(SW_USES_config core)
set(SW_USES_model config)
set(SW_USES_sim model)
set(SW_USES_io core)
set(SW_USES_signal core)
set(SW_USES_assess model io signal)
set(SW_USES_plot core)
set(SW_USES_render model io plot)
set(SW_USES_report assess render)
set(SW_USES_pipeline report sim)
set(SW_LIBS_core ${SW_LIBM} Threads::Threads)
set(SW_LIBS_config PkgConfig::CYAML PkgConfig::YAML)
set(SW_LIBS_model PkgConfig::LAPACKE PkgConfig::LAPACK)
set(SW_LIBS_sim PkgConfig::FFTW PkgConfig::LAPACKE)
set(SW_LIBS_io PkgConfig::HDF5 PkgConfig::MATIO PkgConfig::SQLITE PkgConfig::GLIB PkgConfig::CRYPTO)
set(SW_LIBS_signal PkgConfig::FFTW PkgConfig::NLOPT)
set(SW_LIBS_assess PkgConfig::JANSSON PkgConfig::LAPACKE PkgConfig::NLOPT)
set(SW_LIBS_plot PkgConfig::CAIRO PkgConfig::CAIRO_PDF PkgConfig::CAIRO_PNG PkgConfig::CAIRO_SVG PkgConfig::PANGOCAIRO PkgConfig::GLIB)
set(SW_LIBS_render PkgConfig::OSMESA PkgConfig::PNG PkgConfig::CAIRO PkgConfig::PANGOCAIRO)
set(SW_LIBS_report PkgConfig::JANSSON PkgConfig::CAIRO PkgConfig::CAIRO_PDF PkgConfig::PANGOCAIRO PkgConfig::GLIB)
set(SW_LIBS_pipeline PkgConfig::JANSSON PkgConfig::HDF5)
foreach(m ${SW_MODULES})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${m}/*.c)
  add_library(sw_${m} STATIC ${_src})
  target_compile_options(sw_${m} PRIVATE ${SW_WARNINGS})
  target_include_directories(sw_${m} PUBLIC ${CMAKE_SOURCE_DIR}/src/${m}/include
                                     PRIVATE ${CMAKE_SOURCE_DIR}/src/${m})
  foreach(d ${SW_USES_${m}})
    target_link_libraries(sw_${m} PUBLIC sw_${d})
  endforeach()
  target_link_libraries(sw_${m} PUBLIC ${SW_LIBS_${m}})
endforeach()
# core holds the asset table (sw_core.h declares it); the generated table is data
# only: keep -Wpedantic off it (long string literals)
target_sources(sw_core PRIVATE ${SW_ASSETS_C})
target_compile_definitions(sw_core PUBLIC SW_VERSION="${PROJECT_VERSION}")
set_source_files_properties(${SW_ASSETS_C} PROPERTIES COMPILE_OPTIONS "-w")
# every module, for the program, the tests and the benchmarks
add_library(swcore INTERFACE)
foreach(m ${SW_MODULES})
  target_link_libraries(swcore INTERFACE sw_${m})
endforeach()

# ---- translations: po/strainwatch.pot, the compiled catalogues (cmake/SwI18n.cmake) ----
include(cmake/SwI18n.cmake)

file(GLOB SW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.c)
add_executable(strainwatch ${SW_CLI_SOURCES})
target_compile_options(strainwatch PRIVATE ${SW_WARNINGS})
target_link_libraries(strainwatch PRIVATE sw_pipeline)
add_dependencies(strainwatch translations)

add_subdirectory(man)
add_subdirectory(completions)

# ---- tests and benchmarks ----
enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)

# ---- install rules (cmake --install) and the Debian package (cpack -G DEB) ----
include(cmake/SwInstall.cmake)
include(cmake/SwPackage.cmake)
