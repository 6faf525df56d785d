#!/usr/bin/env bash
# tests/install/setup_lock_test.sh: scripts/setup waits for a package lock that another process holds
# (as unattended upgrades do at boot), saying once who holds it, and past its timeout says what to do.
#
#   setup_lock_test.sh wait    SOURCE_DIR   hold the dpkg lock 4 s; setup installs a missing package
#                                           after it (the package is removed again afterwards)
#   setup_lock_test.sh timeout SOURCE_DIR   hold it 60 s; setup with a 2 s timeout gives up with the
#                                           holder's pid and the advice, before running apt-get
#
# Exit status: 0 pass, 1 fail, 77 skipped (not root, or no apt-get or python3).
set -uo pipefail
mode=$1 src=$2
lock=/var/lib/dpkg/lock-frontend
[ "$(id -u)" -eq 0 ] || { echo "SKIP: not root (setup installs packages)"; exit 77; }
command -v apt-get >/dev/null && command -v python3 >/dev/null || { echo "SKIP: no apt-get or python3"; exit 77; }
[ -e "$lock" ] || { echo "SKIP: no $lock"; exit 77; }

# hold the lock as dpkg does (an fcntl write lock) for $1 seconds, in the background
hold_lock() {
  python3 -c 'import fcntl, sys, time
f = open(sys.argv[1], "w"); fcntl.lockf(f, fcntl.LOCK_EX); print("held", flush=True); time.sleep(float(sys.argv[2]))' \
    "$lock" "$1" > "$scratch/holder.out" &
  holder=$!
  for _ in $(seq 50); do grep -q held "$scratch/holder.out" 2>/dev/null && return 0; sleep 0.1; done
  echo "FAIL: could not take $lock"; exit 1
}
scratch=$(mktemp -d); trap 'kill "${holder:-}" 2>/dev/null; rm -rf "$scratch"' EXIT

case $mode in
wait)
  pkg=hello   # a tiny package of Debian's, not one hopbench needs
  if dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    echo "SKIP: $pkg is installed already (this test installs and removes it)"; exit 77
  fi
  hold_lock 4
  HOPBENCH_EXTRA_PACKAGES=$pkg HOPBENCH_SETUP_NO_BUILD=1 "$src/scripts/setup" > "$scratch/out" 2>&1
  rc=$?
  DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=60 purge -y -qq "$pkg" >/dev/null 2>&1
  cat "$scratch/out"
  [ "$rc" -eq 0 ] || { echo "FAIL: setup exited $rc after the lock was freed"; exit 1; }
  n=$(grep -c "waiting for the package lock $lock, held by process $holder " "$scratch/out")
  [ "$n" -eq 1 ] || { echo "FAIL: the wait was announced $n times, not once, naming process $holder"; exit 1; }
  grep -q "the package lock is free after" "$scratch/out" || { echo "FAIL: no word that the lock was freed"; exit 1; }
  ;;
timeout)
  hold_lock 60
  start=$(date +%s)
  HOPBENCH_EXTRA_PACKAGES=hopbench-no-such-package HOPBENCH_APT_LOCK_TIMEOUT=2 HOPBENCH_SETUP_NO_BUILD=1 \
    "$src/scripts/setup" > "$scratch/out" 2>&1
  rc=$?
  took=$(( $(date +%s) - start ))
  cat "$scratch/out"
  [ "$rc" -eq 1 ] || { echo "FAIL: setup exited $rc, not 1, when the lock stayed held"; exit 1; }
  grep -q "still held by process $holder .* after 2 s" "$scratch/out" || { echo "FAIL: the message does not name the holder and the timeout"; exit 1; }
  grep -q "then run this command again" "$scratch/out" || { echo "FAIL: the message does not say what to do"; exit 1; }
  grep -q "hopbench-no-such-package" "$scratch/out" && grep -q "^E:" "$scratch/out" && { echo "FAIL: apt-get ran"; exit 1; }
  [ "$took" -lt 30 ] || { echo "FAIL: setup took $took s with a 2 s timeout"; exit 1; }
  ;;
*) echo "usage: $0 wait|timeout SOURCE_DIR"; exit 2 ;;
esac
echo "PASS: $mode"
