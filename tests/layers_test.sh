#!/usr/bin/env bash
# layers_test.sh SRC_DIR BUILD_DIR: the layer table of cmake/layers.cmake holds for the project's
# tree and is enforced twice. The source check refuses, in a scratch copy of the tree, each planted
# way round it (angle brackets, any spacing, a .hpp file, a subfolder, a relative path, a
# third-party header not on the layer's list, a computed include, a source in no layer) and a
# forbidden include in every layer, and accepts the allowed spellings. The compiler refuses the
# same forbidden include in every layer: each layer's probe target (tests/CMakeLists.txt) compiles
# with exactly the include roots of the layer's own sources.
set -u
src=$1
build=${2:-}
fail=0
checks=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the forbidden and an allowed include of each layer (the allowed one names a header that exists)
layers=(util control terrain eval config model sim report batch app)
declare -A folder=([util]=src/util [control]=src/control [terrain]=terrain [eval]=eval
  [config]=src/config [model]=src/model [sim]=src/sim [report]=src/report [batch]=src/batch [app]=src/app)
declare -A forbidden=([util]=terrain/terrain.h [control]=sim/simulation.h [terrain]=eval/rows.h
  [eval]=config/config.h [config]=terrain/generator.h [model]=sim/params.h [sim]=batch/batch.h
  [report]=sim/simulation.h [batch]=app/commands.h [app]=model/feet.h)
declare -A allowed=([util]=util/hash.h [control]=util/units.h [terrain]=util/files.h
  [eval]=terrain/terrain.h [config]=model/params.h [model]=control/ground_angle.h
  [sim]=model/feet.h [report]=config/config.h [batch]=sim/simulation.h [app]=batch/batch.h)

check_tree() {  # tree: runs the source check on it, output in $out, status in $rc
  out=$(cmake -DHOPBENCH_LAYERS_ROOT="$1" -P "$src/cmake/layers.cmake" 2>&1)
  rc=$?
}

check_tree "$src"
checks=$((checks + 1))
[ $rc -eq 0 ] || { echo "FAIL: the project's own tree is refused: $out"; fail=1; }

# two scratch copies of the layer folders: one gets every planted include that must be refused (each
# in a file of its own; the check reports them all), the other every one that must be accepted
for t in refuse accept; do
  mkdir -p "$tmp/$t"
  cp -r "$src/src" "$src/terrain" "$src/eval" "$src/cmake" "$tmp/$t/"
done
plants=()
declare -A reasons=()
plant() {  # tree path line
  mkdir -p "$(dirname "$tmp/$1/$2")"
  printf '// planted\n%s\n' "$3" > "$tmp/$1/$2"
}
refused() {  # path line reasons...: the check refuses this file (line 2) for these reasons
  plant refuse "$1" "$2"
  plants+=("$1")
  shift 2
  reasons[${#plants[@]}]=$(printf '%s\n' "$@")
}
accepted() { plant accept "$1" "$2"; }

# the ways round a one-level, one-spelling check
refused src/control/loop.cpp '#include <sim/simulation.h>' "control may see only" "loop.cpp:2: '#include <sim/simulation.h>'"
refused src/control/spaced.cpp '#  include "sim/simulation.h"' "control may see only"
refused src/control/indented.cpp '  # include<sim/simulation.h>' "control may see only"
refused src/control/loop.hpp '#include "sim/simulation.h"' "control may see only"
refused src/control/detail/deep/loop.h '#include "sim/simulation.h"' "control may see only"
refused src/control/relative.cpp '#include "../sim/simulation.h"' "a relative or absolute path"
refused src/batch/relative.cpp '#include "./../app/commands.h"' "a relative or absolute path"
refused src/control/hash.cpp '#include "util/hash.h"' "control may see only" "util/units.h"
refused src/batch/x.cpp '#include <boost/optional.hpp>' "<boost/optional.hpp> is not on batch's list"
refused terrain/x.cpp '#include <gmpxx.h>' "<gmpxx.h> is not on terrain's list"
refused terrain/quoted.cpp '#include "gmpxx.h"' "third-party headers take <>"
refused src/control/x.h '#include <ode/ode.h>' "<ode/ode.h> is not on control's list"
refused src/batch/cli.cpp '#include <CLI/CLI.hpp>' "<CLI/CLI.hpp> is not on batch's list"
refused src/report/x.cpp '#include <omp.h>' "<omp.h> is not on report's list"
refused src/sim/x.cpp '#include HOP_HEADER' "must name its header literally"
refused src/stray.cpp '#include <vector>' "belongs to no layer"
# a forbidden include in each layer
for l in "${layers[@]}"; do
  refused "${folder[$l]}/forbidden.cpp" "#include \"${forbidden[$l]}\"" "$l may see only"
done
# what is allowed stays allowed, in any spelling
accepted src/control/x.cpp '#   include   "util/units.h"'
accepted src/sim/detail/x.h '#include <sim/simulation.h>'
accepted src/sim/detail/y.h '#include "sim/params.h"'
accepted terrain/x.cpp '#include <CGAL/Polygon_2.h>'
accepted src/config/x.cpp '#include <toml++/toml.h>'
for l in "${layers[@]}"; do
  accepted "${folder[$l]}/planted.cpp" "#include \"${allowed[$l]}\""
done

check_tree "$tmp/refuse"
checks=$((checks + 1))
[ $rc -ne 0 ] || { echo "FAIL: the planted includes were not refused"; fail=1; }
[ "$(grep -c "$tmp/refuse/" <<<"$out")" -eq ${#plants[@]} ] ||
  { echo "FAIL: not exactly the ${#plants[@]} planted files refused: $out"; fail=1; }
for i in "${!plants[@]}"; do
  p=${plants[$i]}
  line=$(grep -F "$tmp/refuse/$p:" <<<"$out")
  checks=$((checks + 1))
  [ -n "$line" ] || { echo "FAIL: $p was not refused: $out"; fail=1; continue; }
  while IFS= read -r w; do
    grep -qF -- "$w" <<<"$line" || { echo "FAIL: $p: no '$w' in: $line"; fail=1; }
  done <<<"${reasons[$((i + 1))]}"
done
check_tree "$tmp/accept"
checks=$((checks + 1))
[ $rc -eq 0 ] || { echo "FAIL: allowed includes were refused: $out"; fail=1; }

# the compiler: each layer's probe compiles the allowed include and refuses the forbidden one
if [ -n "$build" ]; then
  probe_dir="$build/tests/layer-probes"
  compile() {  # layer include: builds the layer's probe with that include, output in $out
    printf '// written by tests/layers_test.sh\n#include "%s"\n' "$2" > "$probe_dir/$1.cpp"
    out=$(cmake --build "$build" --target "hopbench_layer_probe_$1" 2>&1)
    rc=$?
  }
  for l in "${layers[@]}"; do
    compile "$l" "${allowed[$l]}"
    checks=$((checks + 1))
    [ $rc -eq 0 ] || { echo "FAIL: $l's probe does not compile '${allowed[$l]}': $out"; fail=1; }
    compile "$l" "${forbidden[$l]}"
    checks=$((checks + 1))
    if [ $rc -eq 0 ] || ! grep -qF "${forbidden[$l]}: No such file" <<<"$out"; then
      echo "FAIL: $l compiled '#include \"${forbidden[$l]}\"': $out"; fail=1
    fi
    printf '// written by tests/layers_test.sh\n' > "$probe_dir/$l.cpp"
  done
fi

[ $fail = 0 ] && echo "layers: $checks checks passed"
exit $fail
