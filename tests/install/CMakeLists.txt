# The installed tree and the Debian package, through cmake --install and cpack (label
# "install": ctest -L install). Each builds on the whole build (every installed target) and
# takes well under two minutes. Ports 31000-31199 on loopback.
add_test(NAME install.relocated
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/relocated_install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} ${GARCIA_PYTHON_INSTALL_DIR})
add_test(NAME install.deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package_test.sh ${CMAKE_BINARY_DIR}
                 ${GARCIA_PYTHON_INSTALL_DIR} ${PROJECT_VERSION})
set_tests_properties(install.relocated install.deb PROPERTIES
  LABELS install TIMEOUT 300 RESOURCE_LOCK garcia_install)
