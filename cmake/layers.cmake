# layers.cmake: the dependency direction of the code, checked at configure time.
#
# Each folder may include its own headers and those of the layers listed for it, and only the
# third-party headers listed for it. A violation stops the configure with the file, the line and
# the rule, so that the layering in docs/architecture.md cannot drift.
#   hopbench_allow(FOLDER LAYERS... [SYSTEM prefixes...])
# A layer name "X/params.h" allows only that header of layer X (parameter structs, no code).

# in script mode (cmake -DHOPBENCH_LAYERS_ROOT=DIR -P cmake/layers.cmake) it checks another tree
if(NOT DEFINED HOPBENCH_LAYERS_ROOT)
  set(HOPBENCH_LAYERS_ROOT "${CMAKE_SOURCE_DIR}")
endif()

function(hopbench_allow folder)
  cmake_parse_arguments(A "" "" "LAYERS;SYSTEM" ${ARGN})
  file(GLOB files "${HOPBENCH_LAYERS_ROOT}/${folder}/*.h" "${HOPBENCH_LAYERS_ROOT}/${folder}/*.cpp")
  set(layer "${folder}")
  string(REGEX REPLACE "^src/" "" layer "${layer}")
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "^#include [<\"]")
    foreach(line IN LISTS lines)
      if(line MATCHES "^#include \"([^\"]+)\"")
        set(inc "${CMAKE_MATCH_1}")
        set(ok FALSE)
        if(NOT inc MATCHES "/" OR inc MATCHES "^${layer}/")
          set(ok TRUE)  # a header of its own folder
        endif()
        foreach(l IN LISTS A_LAYERS)
          if(l MATCHES "\\.h$")
            if(inc STREQUAL l)
              set(ok TRUE)
            endif()
          elseif(inc MATCHES "^${l}/" OR inc STREQUAL l)
            set(ok TRUE)
          endif()
        endforeach()
        if(NOT ok)
          message(FATAL_ERROR "layers: ${f}: '${line}': ${folder} may include only ${A_LAYERS} "
                              "(cmake/layers.cmake, docs/architecture.md)")
        endif()
      elseif(line MATCHES "^#include <([^>/]+)[/>]")
        set(top "${CMAKE_MATCH_1}")
        # third-party headers, each confined to the layers that may use it
        if(top MATCHES "^(ode|CGAL|omp\\.h|CLI|toml\\+\\+|nlohmann|Eigen|benchmark|catch2)$")
          list(FIND A_SYSTEM "${top}" found)
          if(found LESS 0)
            message(FATAL_ERROR "layers: ${f}: '${line}': ${folder} may not use <${top}> "
                                "(allowed there: ${A_SYSTEM})")
          endif()
        endif()
      endif()
    endforeach()
  endforeach()
endfunction()

hopbench_allow(src/util)
hopbench_allow(src/control LAYERS util/units.h)
hopbench_allow(terrain LAYERS util SYSTEM CGAL)
hopbench_allow(eval LAYERS terrain util SYSTEM Eigen)
hopbench_allow(src/config
  LAYERS util terrain/params.h eval/params.h control/params.h model/params.h sim/params.h
  SYSTEM toml++)
hopbench_allow(src/model LAYERS control terrain util SYSTEM ode)
hopbench_allow(src/sim LAYERS model control eval terrain util SYSTEM ode)
hopbench_allow(src/report LAYERS eval terrain config util SYSTEM nlohmann)
hopbench_allow(src/batch LAYERS sim report config eval terrain util version.h SYSTEM omp.h nlohmann)
hopbench_allow(src/app LAYERS batch config eval terrain util version.h SYSTEM CLI nlohmann)
