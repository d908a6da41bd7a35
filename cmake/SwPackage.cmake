# The Debian package: in a Release build directory,
#   cmake -S . -B build-rel -G Ninja -DCMAKE_BUILD_TYPE=Release -DSW_WERROR=OFF -DCMAKE_INSTALL_PREFIX=/usr
#   cmake --build build-rel && (cd build-rel && cpack -G DEB)
# writes strainwatch_<version>_<arch>.deb (scripts/deb-check.sh installs it in a bare
# Debian 12 and runs the demo). The packaged files are those of cmake/SwInstall.cmake
# below /usr, whatever the configured prefix.
set(CPACK_PACKAGE_NAME strainwatch)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "strainwatch")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "condition assessment of railway bridges from train-induced strain")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "strainwatch maintainers <strainwatch@localhost>")
# no homepage: CPACK_DEBIAN_PACKAGE_HOMEPAGE stays unset
# the long description below the summary line (CPack indents it, "." for the
# empty line)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"strainwatch tells a railway's bridge maintenance department which spans of a
high-speed line are losing stiffness, where, and by how much, from the strain
that ordinary passing trains induce in the girders (Li, Li, Lv and Li 2015).
It ingests the strain records of a monitoring system into an SQLite archive,
calibrates each span against a healthy baseline period, assesses later periods
for the location and degree of a stiffness loss, and writes a paged condition
report per span and period (PDF, with figures and a 3-D view of the girder)
and an overview of the line.

The package holds the program, the default report templates to copy and edit,
examples (a bridge configuration, the nightly job for cron or Slurm) and a
systemd timer for the nightly job, which is not enabled on installation.")

# the linked libraries (cairo, pango, OSMesa, FFTW, NLopt, HDF5, matio, ...) by
# dpkg-shlibdeps; what is used but not linked: the fonts of the default templates
# and figures (DejaVu Sans, its oblique faces from fonts-dejavu-extra for the
# italic α and β of the figures; Noto Sans CJK SC for zh-CN.tmpl). OSMesa's llvmpipe is
# inside libOSMesa.so.8 (libosmesa6 needs no libgl1-mesa-dri).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, fonts-dejavu-extra, fonts-noto-cjk")

# the system user of the nightly service; systemd reloaded; the timer left disabled
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_SOURCE_DIR}/cmake/deb/postinst ${CMAKE_SOURCE_DIR}/cmake/deb/prerm
    ${CMAKE_SOURCE_DIR}/cmake/deb/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_GENERATOR DEB)
include(CPack)
