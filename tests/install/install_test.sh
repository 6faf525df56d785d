#!/usr/bin/env bash
# tests/install/install_test.sh: the installed tree of hopbench, from `cmake --install` or from the
# Debian package, holds what cmake/install.cmake promises, and its binary runs away from the source
# and build trees. Installs only into SCRATCH (never into the system: no dpkg -i).
#
#   install_test.sh prefix BUILD_DIR SOURCE_DIR VERSION SCRATCH   cmake --install BUILD --prefix SCRATCH/prefix
#   install_test.sh deb    BUILD_DIR SOURCE_DIR VERSION SCRATCH   cpack -G DEB, dpkg-deb -I / -c / -x
#
# Exit status: 0 pass, 1 fail (every failed check is named), 77 skipped (a tool is missing).
set -uo pipefail
mode=$1 build=$2 src=$3 version=$4 scratch=$5
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
need() { command -v "$1" >/dev/null || { echo "SKIP: $1 not installed ($2)" >&2; exit 77; }; }

rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
unset LD_LIBRARY_PATH

# --- the tree under a prefix P -------------------------------------------------------------------
# the subcommands and each one's long options, read from the help of the installed binary itself
subcommands() { "$1" --help | awk '/^Subcommands:/{s=1; next} s && /^$/{exit} s{print $1}'; }
long_options() { "$1" "$2" --help | grep -oE '^  (-[a-z],)?--[a-z][a-z-]*' | sed 's/.*,//; s/^ *//'; }

check_files() {
  local p=$1 f
  [ -x "$p/bin/hopbench" ] || fail "$p/bin/hopbench: missing or not executable"
  [ -x "$p/share/hopbench/slurm/nightly.sbatch" ] || fail "$p/share/hopbench/slurm/nightly.sbatch: missing or not executable"
  for f in share/man/man1/hopbench.1.gz share/bash-completion/completions/hopbench \
           share/hopbench/configs/default.toml share/hopbench/configs/nightly.toml \
           share/hopbench/terrains/README.md \
           share/doc/hopbench/README.md share/doc/hopbench/LICENSE share/doc/hopbench/copyright; do
    [ -f "$p/$f" ] || fail "$p/$f: missing"
  done
  for f in "$src"/data/scenarios/*.toml "$src"/data/terrains/*.csv; do
    [ -f "$p/share/hopbench/${f#"$src"/data/}" ] || fail "$p/share/hopbench/${f#"$src"/data/}: missing"
  done
  for f in "$src"/docs/*.md; do
    [ -f "$p/share/doc/hopbench/docs/${f##*/}" ] || fail "$p/share/doc/hopbench/docs/${f##*/}: missing"
  done
  # a build-tree RPATH would make the installed binary load the build's libraries, or none
  if readelf -d "$p/bin/hopbench" | grep -qE 'R(UN)?PATH'; then
    fail "$p/bin/hopbench has an RPATH/RUNPATH: $(readelf -d "$p/bin/hopbench" | grep -E 'R(UN)?PATH')"
  fi
}

check_man() {
  local p=$1 page=$1/share/man/man1/hopbench.1.gz text sub opt
  [ -f "$page" ] || return
  text=$(gzip -dc "$page") || { fail "$page: not gzip"; return; }
  grep -qx '\.SH NAME' <<<"$text" || fail "man page: no NAME section"
  grep -A1 -x '\.SH NAME' <<<"$text" | grep -q '^hopbench \\- ' || fail "man page: NAME is not 'hopbench \\- ...'"
  grep -qx '\.SH SYNOPSIS' <<<"$text" || fail "man page: no SYNOPSIS section"
  grep -qx '\.SH EXIT STATUS' <<<"$text" || fail "man page: no EXIT STATUS section"
  grep -q "^\.TH HOPBENCH 1 .*\"hopbench $version\"" <<<"$text" || fail "man page: .TH does not name hopbench $version"
  for sub in $(subcommands "$p/bin/hopbench"); do
    grep -qx "\.SS \"hopbench $sub\"" <<<"$text" || fail "man page: no subsection for subcommand '$sub'"
    grep -q "^\\\\fBhopbench $sub\\\\fR" <<<"$text" || fail "man page: no synopsis line for '$sub'"
    for opt in $(long_options "$p/bin/hopbench" "$sub"); do
      grep -qF "\\fB${opt//-/\\-}\\fR" <<<"$text" || fail "man page: option $opt of '$sub' missing"
    done
  done
  # the page must format without a warning, as man shows it
  if command -v man >/dev/null; then
    local out err
    out=$(MANWIDTH=80 MAN_KEEP_FORMATTING= man --warnings -l "$page" 2>"$scratch/man.err")
    err=$(cat "$scratch/man.err")
    [ -z "$err" ] || fail "man -l --warnings: $err"
    grep -q '^NAME' <<<"$out" && grep -q '^SYNOPSIS' <<<"$out" && grep -q '^   hopbench run' <<<"$out" \
      || fail "man -l: the formatted page lacks NAME, SYNOPSIS or 'hopbench run'"
  elif command -v groff >/dev/null; then
    err=$(gzip -dc "$page" | groff -man -Tutf8 -ww -z 2>&1)
    [ -z "$err" ] || fail "groff -ww: $err"
  else
    echo "note: neither man nor groff installed: the page was checked as text only" >&2
  fi
}

check_completion() {
  local p=$1 file=$1/share/bash-completion/completions/hopbench sub got want
  [ -f "$file" ] || return
  bash -n "$file" || { fail "$file: bash -n refuses it"; return; }
  # complete WORD... : what the registered function offers for the last word (no bash-completion needed)
  cat >"$scratch/complete.sh" <<'EOF'
source "$1"; shift
spec=$(complete -p hopbench) || exit 3
fn=$(sed -n 's/.*-F \([^ ]*\) hopbench$/\1/p' <<<"$spec")
COMP_WORDS=(hopbench "$@"); COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 )); COMPREPLY=()
"$fn"
printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' '
EOF
  completions() { bash --norc --noprofile "$scratch/complete.sh" "$file" "$@"; }
  got=$(completions r) want=$(subcommands "$p/bin/hopbench" | grep '^r' | sort | tr '\n' ' ')
  [ "$got" = "$want" ] && [ "$got" = "replay report run " ] || fail "completion of 'hopbench r': '$got', want '$want'"
  # the choices that `run --help` gives for --progress, e.g. WHEN:{auto,always,never}
  want=$("$p/bin/hopbench" run --help | grep -oE '^  --progress [^ ]*\{[^}]*\}' | sed 's/.*{//; s/}//' | tr ',' '\n' | sort | tr '\n' ' ')
  got=$(completions run --progress "")
  [ "$got" = "$want" ] && [[ $got == *always* ]] || fail "completion of 'hopbench run --progress ': '$got', want '$want'"
  got=$(completions run --progress = al)
  [ "$got" = "always " ] || fail "completion of 'hopbench run --progress=al': '$got'"
  for sub in $(subcommands "$p/bin/hopbench"); do
    got=$(completions "$sub" --) want=$(long_options "$p/bin/hopbench" "$sub" | sort | tr '\n' ' ')
    [ "$got" = "$want" ] || fail "completion of 'hopbench $sub --': '$got', want '$want'"
  done
}

# runs the installed binary from a scratch folder, with a minimal environment
check_runs() {
  local p=$1 bin=$1/bin/hopbench work=$scratch/work out rows
  mkdir -p "$work" && cd "$work" || return
  run() { env -i PATH=/usr/bin:/bin HOME="$work" "$bin" "$@"; }
  out=$(run --version) || fail "hopbench --version failed"
  [[ $out == "hopbench $version "* ]] || fail "hopbench --version: '$out', want 'hopbench $version (...)'"
  run run --terrains 2 --duration 2 --feet A --progress never >run.log 2>&1 || fail "default batch failed: $(cat run.log)"
  rows=$(wc -l <hopbench-out/runs.csv 2>/dev/null)
  [ "${rows:-0}" = 3 ] || fail "default batch: runs.csv has ${rows:-no} lines, want a header and 2 runs"
  [ -s hopbench-out/report.html ] || fail "default batch: no report.html"
  run run "$p/share/hopbench/scenarios/slippery.toml" --terrains 1 --duration 1 --progress never --out scen \
    >scen.log 2>&1 || fail "installed scenario slippery.toml: $(cat scen.log)"
  run run --terrain-file "$p/share/hopbench/terrains/crest-10deg.csv" --duration 1 --feet B --progress never \
    --out crest >crest.log 2>&1 || fail "installed terrain crest-10deg.csv: $(cat crest.log)"
  run config "$p/share/hopbench/configs/default.toml" >/dev/null 2>cfg.log || fail "installed default.toml: $(cat cfg.log)"
  cd "$scratch" || return
}

# the default batch with the source and build trees out of the way: a copy of the installed tree
# runs in a private mount namespace where both are hidden under empty tmpfs mounts (needs root)
check_hidden() {
  local p=$1 tmp rows
  if ! unshare -m true 2>/dev/null; then
    echo "note: unshare -m not permitted here: the run with hidden source and build trees is skipped" >&2
    return
  fi
  tmp=$(mktemp -d /tmp/hopbench-install-test.XXXXXX) || return
  cp -a "$p" "$tmp/prefix"
  (cd "$tmp" && unshare -m sh -c 'mount -t tmpfs none "$1" && mount -t tmpfs none "$2" &&
      [ -z "$(ls -A "$2")" ] && exec env -i PATH=/usr/bin:/bin "$3" run --terrains 2 --duration 2 --feet A \
      --progress never --out out' sh "$build" "$src" "$tmp/prefix/bin/hopbench") >"$tmp/hidden.log" 2>&1 \
    || fail "default batch with the source tree hidden: $(cat "$tmp/hidden.log")"
  rows=$(wc -l <"$tmp/out/runs.csv" 2>/dev/null)
  [ "${rows:-0}" = 3 ] || fail "default batch with the source tree hidden: runs.csv has ${rows:-no} lines"
  rm -rf "$tmp"
}

check_tree() { check_files "$1"; check_man "$1"; check_completion "$1"; check_runs "$1"; check_hidden "$1"; }

case $mode in
  prefix)
    cmake --install "$build" --prefix "$scratch/prefix" >"$scratch/install.log" 2>&1 \
      || { cat "$scratch/install.log" >&2; fail "cmake --install failed"; exit 1; }
    check_tree "$scratch/prefix"
    ;;
  deb)
    need cpack "CMake"
    need dpkg-deb "dpkg"
    need dpkg-shlibdeps "dpkg-dev: scripts/setup installs it"
    cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/pkg" >"$scratch/cpack.log" 2>&1 \
      || { cat "$scratch/cpack.log" >&2; fail "cpack -G DEB failed"; exit 1; }
    debs=("$scratch"/pkg/hopbench_"$version"_*.deb)
    [ ${#debs[@]} = 1 ] && [ -f "${debs[0]}" ] || { fail "no hopbench_${version}_ARCH.deb in $scratch/pkg"; exit 1; }
    deb=${debs[0]}
    info=$(dpkg-deb -I "$deb") || fail "dpkg-deb -I $deb failed"
    field() { dpkg-deb -f "$deb" "$1"; }
    [ "$(field Package)" = hopbench ] || fail "Package: '$(field Package)'"
    [ "$(field Version)" = "$version" ] || fail "Version: '$(field Version)', want $version"
    [ "$(field Architecture)" = "$(dpkg --print-architecture)" ] || fail "Architecture: '$(field Architecture)'"
    [ -n "$(field Maintainer)" ] || fail "no Maintainer"
    grep -q '^ Description: batch terrain generator' <<<"$info" || fail "dpkg-deb -I: no Description"
    depends=$(field Depends)
    # the package names of Depends, one a line ("libode8 (>= 2:0.16.2), libc6 ..." -> libode8, libc6)
    names=$(tr ',|' '\n\n' <<<"$depends" | awk 'NF {print $1}')
    grep -qE '^libode[0-9]+$' <<<"$names" || fail "Depends lacks libode: '$depends'"
    for pkg in libgomp1 libstdc++6 libc6; do
      grep -qxF "$pkg" <<<"$names" || fail "Depends lacks $pkg: '$depends'"
    done
    grep -qE -- '-dev$' <<<"$names" && fail "Depends names a -dev package: '$depends'"
    # nothing outside /usr
    outside=$(dpkg-deb -c "$deb" | awk '{print $6}' | grep -vE '^\./(usr(/.*)?)?$')
    [ -z "$outside" ] || fail "files outside /usr: $outside"
    dpkg-deb -x "$deb" "$scratch/root" || { fail "dpkg-deb -x failed"; exit 1; }
    check_tree "$scratch/root/usr"
    # every library the binary links (NEEDED) comes from a package that Depends names: the packages
    # of their own dependencies (libode8 -> libccd2) then come with them on any Debian 12
    bin=$scratch/root/usr/bin/hopbench
    needed=$(readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
    [ -n "$needed" ] || fail "readelf -d $bin: no NEEDED libraries"
    for soname in $needed; do
      lib=$(ldd "$bin" | awk -v so="$soname" '$1 == so && $2 == "=>" {print $3} $1 ~ "/" so "$" {print $1}')
      [ -n "$lib" ] || { fail "$soname: not found by ldd"; continue; }
      pkg=""
      for path in "$lib" "$(readlink -f "$lib")" "/usr$lib" "${lib#/usr}"; do
        pkg=$(dpkg -S "$path" 2>/dev/null | head -1 | cut -d: -f1) && [ -n "$pkg" ] && break
      done
      if [ -z "$pkg" ]; then
        fail "$lib: no Debian package owns it"
      elif ! grep -qxF "$pkg" <<<"$names"; then
        fail "$lib (package $pkg) is not in Depends: '$depends'"
      fi
    done
    ;;
  *) echo "usage: $0 prefix|deb BUILD_DIR SOURCE_DIR VERSION SCRATCH" >&2; exit 2 ;;
esac

if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "install test ($mode): all checks passed"
