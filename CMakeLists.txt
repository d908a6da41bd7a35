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

# Warnings of STYLE.md; -ffp-contract=off keeps floating-point results identical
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
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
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
sw_require(LAPACKE    lapacke      liblapacke-dev)
sw_require(LAPACK     lapack       liblapack-dev)
sw_require(GLIB       glib-2.0     libglib2.0-dev)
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

# ---- the static library: every module but cli ----
set(SW_MODULES core config model sim io signal assess plot render report pipeline)
set(SW_LIB_SOURCES ${SW_ASSETS_C})
foreach(m ${SW_MODULES})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${m}/*.c)
  list(APPEND SW_LIB_SOURCES ${_src})
endforeach()
add_library(swcore STATIC ${SW_LIB_SOURCES})
target_compile_options(swcore PRIVATE ${SW_WARNINGS})
foreach(m ${SW_MODULES})
  target_include_directories(swcore PUBLIC ${CMAKE_SOURCE_DIR}/src/${m})
endforeach()
target_compile_definitions(swcore PUBLIC SW_VERSION="${PROJECT_VERSION}")
target_link_libraries(swcore PUBLIC
  ${SW_DEP_TARGETS} ${SW_LIBM} Threads::Threads)
# the generated asset table is data only; keep -Wpedantic off it (long string literals)
set_source_files_properties(${SW_ASSETS_C} PROPERTIES COMPILE_OPTIONS "-w")

file(GLOB SW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.c)
add_executable(strainwatch ${SW_CLI_SOURCES})
target_compile_options(strainwatch PRIVATE ${SW_WARNINGS})
target_link_libraries(strainwatch PRIVATE swcore)

add_subdirectory(man)
add_subdirectory(completions)

# ---- tests and benchmarks ----
enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
