# cmake --install gives bin/ssltool and lib/libssltool.so that run from wherever the prefix is: no
# RUNPATH names the build tree (cmake/check_install.cmake).
add_test(NAME install:relative_runpath
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
          -P ${PROJECT_SOURCE_DIR}/cmake/check_install.cmake)
