#!/usr/bin/env bash
# tests/fuzz/run_smoke.sh: builds the libFuzzer targets with clang in their own build directory,
# replays every saved crash input (tests/fuzz/regressions/TARGET/), then fuzzes each target for a
# while (the build under nice -n 19: the machine is shared). Exit 0 when nothing was found; otherwise the input
# that failed is in BUILD/fuzz/artifacts/TARGET/ — add it to tests/fuzz/regressions/TARGET/.
#   tests/fuzz/run_smoke.sh [SECONDS_PER_TARGET (default 30)] [BUILD_DIR (default build-fuzz)]
#   HOPBENCH_FUZZ_TARGETS="config set terrain"   which targets
#   HOPBENCH_FUZZ_JOBS=1                          build jobs
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
secs="${1:-30}"
build="${2:-$src/build-fuzz}"
targets="${HOPBENCH_FUZZ_TARGETS:-config set terrain}"
jobs="${HOPBENCH_FUZZ_JOBS:-1}"

if ! command -v clang++ >/dev/null; then
  echo "run_smoke.sh: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev; scripts/setup does)" >&2
  exit 1
fi
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"

# configure and build: every library instrumented for coverage, ASan and UBSan
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$src" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS="$flags" -DHOPBENCH_FUZZ=ON -DHOPBENCH_TESTS=OFF -DHOPBENCH_BENCH=OFF >/dev/null
tlist=()
for t in $targets; do tlist+=("fuzz_$t"); done
nice -n 19 cmake --build "$build" -j "$jobs" --target "${tlist[@]}" >/dev/null

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for t in $targets; do
  bin="$build/fuzz/fuzz_$t"
  # 1. the saved crash inputs must all pass now
  mapfile -t regs < <(find "$src/tests/fuzz/regressions/$t" -type f ! -name README.md 2>/dev/null | sort)
  if [ ${#regs[@]} -gt 0 ]; then
    if ! nice -n 19 "$bin" -runs=1 "${regs[@]}" >"$build/fuzz/replay-$t.log" 2>&1; then
      echo "run_smoke.sh: $t: a saved regression input fails again (see $build/fuzz/replay-$t.log)" >&2
      tail -30 "$build/fuzz/replay-$t.log" >&2
      status=1
      continue
    fi
    echo "run_smoke.sh: $t: ${#regs[@]} regression inputs pass"
  fi

  # 2. fuzz from the seed corpus (and the bad-input corpus) for SECONDS
  work="$build/fuzz/corpus-$t"
  arts="$build/fuzz/artifacts/$t/"
  mkdir -p "$work" "$arts"
  seeds=("$src/tests/fuzz/corpus/$t")
  case "$t" in
    config) for d in "$src/data/configs" "$src/data/scenarios"; do [ -d "$d" ] && seeds+=("$d"); done ;;
  esac
  [ -d "$src/tests/data/bad/$t" ] && seeds+=("$src/tests/data/bad/$t")
  dict=()
  [ -f "$src/tests/fuzz/$t.dict" ] && dict=("-dict=$src/tests/fuzz/$t.dict")
  # at normal priority: -timeout is wall-clock time, and at nice 19 behind the paper tests (ctest -j)
  # the fuzzer got so little CPU that an ordinary input overran it in CI
  if "$bin" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
       -print_final_stats=1 -artifact_prefix="$arts" "${dict[@]}" "$work" "${seeds[@]}" \
       >"$build/fuzz/fuzz-$t.log" 2>&1; then
    echo "run_smoke.sh: $t: $(grep -E '^stat::number_of_executed_units' "$build/fuzz/fuzz-$t.log" | awk '{print $2}') inputs in ${secs} s, no finding"
  else
    echo "run_smoke.sh: $t: FINDING (log $build/fuzz/fuzz-$t.log, input in $arts)" >&2
    grep -E "ERROR|finding|SUMMARY|Test unit written" "$build/fuzz/fuzz-$t.log" | head -10 >&2
    status=1
  fi
done
exit $status
