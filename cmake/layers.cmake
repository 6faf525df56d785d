# layers.cmake: which layer may see which, as one table that both the compiler and a source check
# enforce (docs/architecture.md, "Include roots").
#
#   hopbench_layer_rule(LAYER FOLDER dir [SEES entries...] [SYSTEM headers...])
#
# SEES lists what the layer's sources may include besides their own headers: a layer name (all of
# its headers), one header of a layer ("model/params.h": parameter structs, no code), or a header
# generated into the build tree ("version.h"). SYSTEM lists the headers outside the project that it
# may include besides the C++ standard library: a folder ("CGAL/": every header under it) or one
# header ("omp.h"). Everything not listed is refused.
#
# The compiler: in project mode each layer gets an include root per entry in the build tree
# (build/layers/<entry>/<layer> -> the layer's folder, or a single header), and hopbench_layer_view
# gives a target the roots of its own layer and of its SEES entries, nothing else: the libraries
# export no include directories of their own, so "sim/simulation.h" is found only where sim is seen.
#
# The source check (at every configure, and in script mode on another tree:
# cmake -DHOPBENCH_LAYERS_ROOT=DIR -P cmake/layers.cmake) covers what the compiler cannot see:
# third-party and system headers (they sit in /usr/include, on every target's path), relative paths
# ("../sim/x.h" is found next to the file), and sources that belong to no layer. It reads every
# source and header under the layer folders recursively and accepts any spacing ("#  include").

if(NOT DEFINED HOPBENCH_LAYERS_ROOT)
  set(HOPBENCH_LAYERS_ROOT "${CMAKE_SOURCE_DIR}")
endif()
set(HOPBENCH_LAYERS "")
set(HOPBENCH_SOURCE_GLOBS *.h *.hh *.hpp *.hxx *.h++ *.c *.cc *.cpp *.cxx *.c++ *.ipp *.inl *.tpp)

# the C++17 standard library: every layer may include it
set(HOPBENCH_STD_HEADERS
  algorithm any array atomic bitset cassert cctype cerrno cfenv cfloat charconv chrono cinttypes
  climits clocale cmath codecvt complex condition_variable csetjmp csignal cstdarg cstddef cstdint
  cstdio cstdlib cstring ctime cuchar cwchar cwctype deque exception execution filesystem
  forward_list fstream functional future initializer_list iomanip ios iosfwd iostream istream
  iterator limits list locale map memory memory_resource mutex new numeric optional ostream queue
  random ratio regex scoped_allocator set shared_mutex sstream stack stdexcept streambuf string
  string_view system_error thread tuple type_traits typeindex typeinfo unordered_map unordered_set
  utility valarray variant vector)

macro(hopbench_layer_rule layer)
  cmake_parse_arguments(_R "" "FOLDER" "SEES;SYSTEM" ${ARGN})
  list(APPEND HOPBENCH_LAYERS ${layer})
  set(HOPBENCH_LAYER_${layer}_FOLDER "${_R_FOLDER}")
  set(HOPBENCH_LAYER_${layer}_SEES "${_R_SEES}")
  set(HOPBENCH_LAYER_${layer}_SYSTEM "${_R_SYSTEM}")
endmacro()

# --- the table (docs/architecture.md draws it) ---------------------------------------------------
set(_params control/params.h model/params.h sim/params.h eval/params.h terrain/params.h)
hopbench_layer_rule(util FOLDER src/util SYSTEM unistd.h fcntl.h sys/stat.h sys/file.h signal.h pthread.h)
hopbench_layer_rule(control FOLDER src/control SEES util/units.h)
hopbench_layer_rule(terrain FOLDER terrain SEES util SYSTEM CGAL/ unistd.h fcntl.h sys/stat.h)
hopbench_layer_rule(eval FOLDER eval SEES terrain util SYSTEM Eigen/ boost/math/ sys/stat.h)
hopbench_layer_rule(config FOLDER src/config SEES util ${_params} SYSTEM toml++/)
hopbench_layer_rule(model FOLDER src/model SEES control terrain util SYSTEM ode/)
hopbench_layer_rule(sim FOLDER src/sim SEES model control eval terrain util SYSTEM ode/)
hopbench_layer_rule(report FOLDER src/report SEES eval terrain config util ${_params} SYSTEM nlohmann/)
hopbench_layer_rule(batch FOLDER src/batch
  SEES sim report config eval terrain util ${_params} version.h
  SYSTEM omp.h nlohmann/ unistd.h fcntl.h dirent.h stdlib.h sys/stat.h sys/resource.h sys/statvfs.h)
# tune: each candidate an ordinary batch (batch.h), searched by NLopt or CMA-ES (on Eigen)
hopbench_layer_rule(tune FOLDER src/tune SEES batch report config eval terrain util sim/simulation.h ${_params}
  SYSTEM nlopt.hpp omp.h nlohmann/ Eigen/)
# app: batch.h hands it sim's interface (simulation.h), not the rest of sim
hopbench_layer_rule(app FOLDER src/app SEES batch config eval terrain util sim/simulation.h ${_params} version.h tune
  SYSTEM CLI/ sys/stat.h)
# the folders that hold layers: a source anywhere else under them belongs to no layer
set(HOPBENCH_LAYER_PARENTS src terrain eval)

# --- the source check ---------------------------------------------------------------------------
# _hopbench_starts_with(text prefix out): a plain prefix test (names such as toml++/ are no regex)
function(_hopbench_starts_with text prefix out)
  string(FIND "${text}" "${prefix}" pos)
  if(pos EQUAL 0)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# _hopbench_seen(layer inc out): is the project header `inc` (layer/path) visible from `layer`?
function(_hopbench_seen layer inc out)
  set(ok FALSE)
  foreach(e IN ITEMS ${layer} ${HOPBENCH_LAYER_${layer}_SEES})
    _hopbench_starts_with("${inc}" "${e}/" under)
    if(inc STREQUAL e OR (under AND NOT e MATCHES "\\."))
      set(ok TRUE)
    endif()
  endforeach()
  set(${out} ${ok} PARENT_SCOPE)
endfunction()

# _hopbench_include_problem(layer file inc kind out): empty when the include is allowed, else why not
function(_hopbench_include_problem layer file inc kind out)
  set(why "")
  string(REGEX MATCH "^[^/]+" top "${inc}")
  list(FIND HOPBENCH_LAYERS "${top}" is_layer)
  get_filename_component(dir "${file}" DIRECTORY)
  if(inc MATCHES "(^|/)\\.\\.?(/|$)" OR inc MATCHES "^/")
    set(why "a relative or absolute path: include a project header by its layer's name (layer/file.h)")
  elseif(kind STREQUAL "quote" AND EXISTS "${dir}/${inc}" AND NOT IS_DIRECTORY "${dir}/${inc}")
    # a header beside the file: its own layer
  elseif(is_layer GREATER_EQUAL 0)
    _hopbench_seen(${layer} "${inc}" ok)
    if(NOT ok)
      string(REPLACE ";" ", " sees "${HOPBENCH_LAYER_${layer}_SEES}")
      set(why "${layer} may see only its own headers and: ${sees}")
    endif()
  elseif(kind STREQUAL "quote")
    list(FIND HOPBENCH_LAYER_${layer}_SEES "${inc}" generated)
    if(generated LESS 0)
      set(why "no header of ${layer} or of a layer it sees has this name (third-party headers take <>)")
    endif()
  else()
    set(ok FALSE)
    list(FIND HOPBENCH_STD_HEADERS "${inc}" std)
    if(std GREATER_EQUAL 0)
      set(ok TRUE)
    endif()
    foreach(s IN LISTS HOPBENCH_LAYER_${layer}_SYSTEM)
      _hopbench_starts_with("${inc}" "${s}" under)
      if(inc STREQUAL s OR (under AND s MATCHES "/$"))
        set(ok TRUE)
      endif()
    endforeach()
    if(NOT ok)
      string(REPLACE ";" ", " sys "${HOPBENCH_LAYER_${layer}_SYSTEM}")
      set(why "<${inc}> is not on ${layer}'s list of headers outside the project (the standard library and: ${sys})")
    endif()
  endif()
  set(${out} "${why}" PARENT_SCOPE)
endfunction()

# _hopbench_line_of(file text out): the line number of the first line of `file` holding `text`
function(_hopbench_line_of file text out)
  file(READ "${file}" content)
  string(FIND "${content}" "${text}" pos)
  string(SUBSTRING "${content}" 0 ${pos} before)
  string(REGEX MATCHALL "\n" newlines "${before}")
  list(LENGTH newlines n)
  math(EXPR n "${n} + 1")
  set(${out} ${n} PARENT_SCOPE)
endfunction()

# _hopbench_check_file(layer file list_var): appends "file:line: include: why" for each refused include
function(_hopbench_check_file layer file list_var)
  set(found "${${list_var}}")
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    set(why "")
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\"")
      _hopbench_include_problem(${layer} "${file}" "${CMAKE_MATCH_1}" quote why)
    elseif(line MATCHES "^[ \t]*#[ \t]*include[ \t]*<([^>]+)>")
      _hopbench_include_problem(${layer} "${file}" "${CMAKE_MATCH_1}" angle why)
    else()
      set(why "an include must name its header literally (\"...\" or <...>)")
    endif()
    if(why)
      _hopbench_line_of("${file}" "${line}" n)
      string(STRIP "${line}" shown)
      list(APPEND found "${file}:${n}: '${shown}': ${why}")
    endif()
  endforeach()
  set(${list_var} "${found}" PARENT_SCOPE)
endfunction()

# hopbench_check_layers(): every source of every layer, then the sources that belong to no layer
function(hopbench_check_layers)
  set(problems "")
  set(checked "")
  foreach(layer IN LISTS HOPBENCH_LAYERS)
    set(globs "")
    foreach(g IN LISTS HOPBENCH_SOURCE_GLOBS)
      list(APPEND globs "${HOPBENCH_LAYERS_ROOT}/${HOPBENCH_LAYER_${layer}_FOLDER}/${g}")
    endforeach()
    file(GLOB_RECURSE files ${globs})
    foreach(f IN LISTS files)
      _hopbench_check_file(${layer} "${f}" problems)
    endforeach()
    list(APPEND checked ${files})
  endforeach()
  foreach(p IN LISTS HOPBENCH_LAYER_PARENTS)
    set(globs "")
    foreach(g IN LISTS HOPBENCH_SOURCE_GLOBS)
      list(APPEND globs "${HOPBENCH_LAYERS_ROOT}/${p}/${g}")
    endforeach()
    file(GLOB_RECURSE files ${globs})
    foreach(f IN LISTS files)
      list(FIND checked "${f}" seen)
      if(seen LESS 0)
        list(APPEND problems "${f}: belongs to no layer (cmake/layers.cmake lists the layer folders)")
      endif()
    endforeach()
  endforeach()
  if(problems)
    list(LENGTH problems n)
    string(REPLACE ";" "\n  " text "${problems}")
    message(FATAL_ERROR "layers: ${n} include(s) across a forbidden edge (cmake/layers.cmake, "
                        "docs/architecture.md):\n  ${text}")
  endif()
endfunction()

hopbench_check_layers()
if(CMAKE_SCRIPT_MODE_FILE)
  return()
endif()

# --- the include roots the compiler sees ---------------------------------------------------------
set(HOPBENCH_LAYER_ROOTS "${CMAKE_BINARY_DIR}/layers")

# _hopbench_root(entry out): the include root of one table entry, made on first use
function(_hopbench_root entry out)
  string(REPLACE "/" "~" name "${entry}")
  set(root "${HOPBENCH_LAYER_ROOTS}/${name}")
  if(entry STREQUAL "version.h")
    set(root "${CMAKE_BINARY_DIR}/generated")  # written at build time (src/CMakeLists.txt)
  elseif(NOT EXISTS "${root}")
    string(REGEX MATCH "^[^/]+" layer "${entry}")
    set(folder "${CMAKE_SOURCE_DIR}/${HOPBENCH_LAYER_${layer}_FOLDER}")
    string(REGEX REPLACE "^[^/]+" "${folder}" target "${entry}")
    get_filename_component(parent "${root}/${entry}" DIRECTORY)
    file(MAKE_DIRECTORY "${parent}")
    file(CREATE_LINK "${target}" "${root}/${entry}" SYMBOLIC)
  endif()
  set(${out} "${root}" PARENT_SCOPE)
endfunction()

# hopbench_layer_view(target LAYER...): the target sees what each LAYER's sources see, nothing more
function(hopbench_layer_view target)
  set(roots "")
  foreach(layer IN LISTS ARGN)
    if(NOT DEFINED HOPBENCH_LAYER_${layer}_FOLDER)
      message(FATAL_ERROR "hopbench_layer_view(${target}): no layer '${layer}' in cmake/layers.cmake")
    endif()
    foreach(e IN ITEMS ${layer} ${HOPBENCH_LAYER_${layer}_SEES})
      _hopbench_root(${e} root)
      list(APPEND roots "${root}")
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES roots)
  target_include_directories(${target} PRIVATE ${roots})
endfunction()

# hopbench_test_view(target LAYER...): what the LAYERs see, and the test helpers ("tests/...")
function(hopbench_test_view target)
  hopbench_layer_view(${target} ${ARGN})
  set(root "${HOPBENCH_LAYER_ROOTS}/tests")
  if(NOT EXISTS "${root}/tests")
    file(MAKE_DIRECTORY "${root}")
    file(CREATE_LINK "${CMAKE_SOURCE_DIR}/tests" "${root}/tests" SYMBOLIC)
  endif()
  target_include_directories(${target} PRIVATE "${root}")
endfunction()
