# install: `cmake --install` into a scratch prefix and the Debian package from `cpack -G DEB`, each
# checked for its files (binary, man page, bash completion, data, docs) and run outside the source
# tree (cmake/install.cmake, README "Installing"). Label install; nothing goes into the real system.
set(_install_test ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh)
add_test(NAME "install: cmake --install gives the binary, man page, completion, data and docs; it runs"
         COMMAND bash ${_install_test} prefix ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${PROJECT_VERSION}
                 ${CMAKE_CURRENT_BINARY_DIR}/prefix-test)
add_test(NAME "install: cpack -G DEB builds a package whose Depends cover its libraries; its binary runs"
         COMMAND bash ${_install_test} deb ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${PROJECT_VERSION}
                 ${CMAKE_CURRENT_BINARY_DIR}/deb-test)
set_tests_properties(
  "install: cmake --install gives the binary, man page, completion, data and docs; it runs"
  "install: cpack -G DEB builds a package whose Depends cover its libraries; its binary runs"
  PROPERTIES LABELS install TIMEOUT 300 SKIP_RETURN_CODE 77 RESOURCE_LOCK build_tree)
# scripts/gen-man on a fake binary: CLI11's layouts, troff escapes, completion, a failing binary
if(Python3_Interpreter_FOUND)
  add_test(NAME "install: gen-man reads CLI11's help layouts into the man page and the completion"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_man_test.py ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/gen-man-test)
  set_tests_properties("install: gen-man reads CLI11's help layouts into the man page and the completion"
                       PROPERTIES LABELS install TIMEOUT 60 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endif()
# scripts/setup and a busy package manager: it waits for the dpkg lock, naming the holder once, and past
# HOPBENCH_APT_LOCK_TIMEOUT says what to do (root only; the first installs and removes Debian's `hello`)
set(_lock_test ${CMAKE_CURRENT_SOURCE_DIR}/setup_lock_test.sh)
add_test(NAME "install: setup waits for a package lock another process holds, then installs"
         COMMAND bash ${_lock_test} wait ${CMAKE_SOURCE_DIR})
add_test(NAME "install: setup gives up on a package lock held past its timeout, naming the holder"
         COMMAND bash ${_lock_test} timeout ${CMAKE_SOURCE_DIR})
set_tests_properties(
  "install: setup waits for a package lock another process holds, then installs"
  "install: setup gives up on a package lock held past its timeout, naming the holder"
  PROPERTIES LABELS install TIMEOUT 600 SKIP_RETURN_CODE 77 RESOURCE_LOCK dpkg)
