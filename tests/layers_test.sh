#!/usr/bin/env bash
# layers_test.sh: cmake/layers.cmake accepts the project's tree and refuses an include across a
# forbidden edge (control -> sim, report -> sim, a CLI header outside app).
set -u
src=$1
fail=0
cmake -DHOPBENCH_LAYERS_ROOT="$src" -P "$src/cmake/layers.cmake" || { echo "FAIL: the project's own tree"; fail=1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check_refused() {  # folder file include expected-words
  rm -rf "$tmp/tree"; mkdir -p "$tmp/tree/$1"
  printf '#include %s\n' "$3" > "$tmp/tree/$1/$2"
  out=$(cmake -DHOPBENCH_LAYERS_ROOT="$tmp/tree" -P "$src/cmake/layers.cmake" 2>&1)
  if [ $? -eq 0 ] || ! grep -q "$4" <<<"$out"; then echo "FAIL: $1/$2 with $3 was not refused: $out"; fail=1; fi
}
check_refused src/control loop.cpp '"sim/simulation.h"' "src/control may include only"
check_refused src/report page.cpp '"sim/sim_world.h"' "src/report may include only"
check_refused src/control x.h '<ode/ode.h>' "may not use <ode>"
check_refused src/batch x.cpp '<CLI/CLI.hpp>' "may not use <CLI>"
check_refused terrain x.cpp '"control/controller.h"' "terrain may include only"
[ $fail = 0 ] && echo "layers: 6 checks passed"
exit $fail
