# cmake/install.cmake: what `cmake --install BUILD --prefix P` puts under P, the man page and the bash
# completion generated from the built binary, and the Debian package (`cpack -G DEB` in BUILD).
# Included once from the top-level CMakeLists.txt, after the hopbench target exists.
#
#   P/bin/hopbench
#   P/share/man/man1/hopbench.1.gz                    generated from the --help texts (scripts/gen-man)
#   P/share/bash-completion/completions/hopbench     generated from the same texts
#   P/share/hopbench/{configs,scenarios,terrains}/   data/ of the source tree, and slurm/nightly.sbatch
#   P/share/doc/hopbench/{README.md,docs/*.md,LICENSE,copyright}
#
# The binary needs none of the shared files at run time (the defaults are compiled in); they are there
# to be named on the command line. The Debian package installs the same tree under /usr.
include(GNUInstallDirs)

# --- man page and bash completion: rebuilt after every link of hopbench ---------------------------
# a plain `cmake --build` makes them (target hopbench_cli_docs in ALL). They need python3 only; without
# it (or when cross-compiling, where the binary cannot run here) they are left out with a warning.
find_package(Python3 COMPONENTS Interpreter)
set(HOPBENCH_MAN_PAGE ${CMAKE_BINARY_DIR}/share/man/man1/hopbench.1.gz)
set(HOPBENCH_COMPLETION ${CMAKE_BINARY_DIR}/share/bash-completion/completions/hopbench)
if(Python3_Interpreter_FOUND AND NOT CMAKE_CROSSCOMPILING)
  add_custom_command(
    OUTPUT ${HOPBENCH_MAN_PAGE} ${HOPBENCH_COMPLETION}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/man/man1
            ${CMAKE_BINARY_DIR}/share/bash-completion/completions
    COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1 ASAN_OPTIONS=detect_leaks=0
            ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/gen-man $<TARGET_FILE:hopbench>
            --man ${HOPBENCH_MAN_PAGE} --completion ${HOPBENCH_COMPLETION}
            --extra ${CMAKE_SOURCE_DIR}/scripts/man-extra.roff
    DEPENDS hopbench ${CMAKE_SOURCE_DIR}/scripts/gen-man ${CMAKE_SOURCE_DIR}/scripts/man-extra.roff
    COMMENT "Generating the man page and the bash completion from hopbench --help"
    VERBATIM)
  add_custom_target(hopbench_cli_docs ALL DEPENDS ${HOPBENCH_MAN_PAGE} ${HOPBENCH_COMPLETION})
  install(FILES ${HOPBENCH_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${HOPBENCH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
else()
  message(WARNING "hopbench: python3 not found (Debian package 'python3') or cross-compiling: "
                  "the man page and the bash completion are not built nor installed")
endif()

# --- the executable, the data, the documentation -------------------------------------------------
install(TARGETS hopbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/configs ${CMAKE_SOURCE_DIR}/data/scenarios ${CMAKE_SOURCE_DIR}/data/terrains
        DESTINATION ${CMAKE_INSTALL_DATADIR}/hopbench)
# the nightly job only: data/slurm/local-cluster is the test cluster of the source tree
install(PROGRAMS ${CMAKE_SOURCE_DIR}/data/slurm/nightly.sbatch DESTINATION ${CMAKE_INSTALL_DATADIR}/hopbench/slurm)
# docs: where Debian keeps them (share/doc/PACKAGE), README.md's relative links intact
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
# the copyright file that Debian expects in share/doc/PACKAGE (machine-readable format, DEP-5)
file(WRITE ${CMAKE_BINARY_DIR}/generated/copyright
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: hopbench
Comment: The full licence text is in LICENSE beside this file.

Files: *
Copyright: the hopbench authors
License: GPL-3.0-or-later
 This program is free software: you can redistribute it and/or modify it under the terms of the GNU
 General Public License as published by the Free Software Foundation, either version 3 of the
 License, or (at your option) any later version.
 .
 On Debian systems, the full text of the GNU General Public License version 3 can be found in the
 file /usr/share/common-licenses/GPL-3.
")
install(FILES ${CMAKE_BINARY_DIR}/generated/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

# --- the Debian package: `cpack -G DEB` in the build directory ------------------------------------
# `cpack` and `make install` package / install what is built, like `cmake --install`, instead of
# first building every target (tests included); `cmake --build BUILD --target package` builds, then packs.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
set(HOPBENCH_PACKAGE_MAINTAINER "hopbench maintainers <maintainers@users.noreply.hopbench.example>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_VERBATIM_VARIABLES ON)  # the values below reach CPack as written
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hopbench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${HOPBENCH_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "batch terrain generator and evaluation harness for a planar one-legged hopper")
set(CPACK_PACKAGE_DESCRIPTION
    "hopbench generates random rough 2D terrains (hills, fractal roughness, steps, friction patches,
obstacles), runs ODE simulations of a planar one-legged hopper with anti-slip control and three foot
designs over them in parallel, and evaluates the runs: falls with their cause, slips, stride chaos,
fall rates with confidence intervals, paired comparisons of feet and variants, failure boundaries,
and a nightly regression verdict. It reproduces and extends Nagle's 1995 anti-slip control work.")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # hopbench_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${HOPBENCH_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends from the libraries the binary links (libode8, libgomp1, libstdc++6, ...): dpkg-shlibdeps,
# of the Debian package dpkg-dev (scripts/setup installs it, and 'file' that CPack needs with it)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "bash-completion")
# `make package_source` packs the source tree without build folders and outputs
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\.git/" "/build/" "/build-[^/]*/" "/hopbench-out/" "/out[^/]*/")
include(CPack)
