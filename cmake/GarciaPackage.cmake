# cpack: the Debian package garcia-arena_<version>_<arch>.deb from the same build and the same
# install rules (cmake/GarciaInstall.cmake), under /usr. `cd build && cpack` writes it;
# `apt-get install ./garcia-arena_*.deb` installs it with its runtime dependencies.
set(GARCIA_DEB_MAINTAINER "garcia-arena maintainers <maintainers@garcia-arena.invalid>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME garcia-arena)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "MuJoCo testbed for multi-robot task allocation (simulated Acroname Garcia robots)")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "${CPACK_PACKAGE_DESCRIPTION_SUMMARY}\n"
    " Each simulated robot is an agent speaking the UDP/TCP protocol of a 2008 thesis over\n"
    " loopback; robots allocate targets with pluggable allocators and drive there in MuJoCo.\n"
    " Ships the arena program, its models and scenarios, the garcia_arena Python package and\n"
    " the allocator plugin headers with a CMake package (find_package(garcia_arena)).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # garcia-arena_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${GARCIA_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Shared libraries (libmujoco2.2.2, libosmesa6, libpng16-16, libtinyxml2-9, libstdc++6, ...)
# computed by dpkg-shlibdeps from the binaries and the Python module; the interpreter the
# module is built for and NumPy (its arrays) listed here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(GARCIA_BUILD_PYTHON)
  math(EXPR GARCIA_PYTHON_NEXT_MINOR "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "python3 (>= 3.${Python3_VERSION_MINOR}), python3 (<< 3.${GARCIA_PYTHON_NEXT_MINOR}), python3-numpy")
endif()
# arena report draws with matplotlib; arena render --frames encodes MP4 with ffmpeg; a plugin
# author builds with a compiler and cmake or pkg-config.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake, g++ | c-compiler, pkg-config")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)  # as Debian ships binaries; debug info stays in the build tree
include(CPack)
