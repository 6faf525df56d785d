# tiny_tune.sh (sourced by the tune CLI tests, with HOPBENCH SCRATCH as their arguments): hop, a fresh
# SCRATCH as the working folder, say (a failure), and tiny.toml — one foot, two parameters, two
# terrains of 3 s, 6 evaluations.
set -u
hop="$1"; scratch="$2"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail=0
say() { echo "FAIL: $*"; fail=1; }

cat > tiny.toml <<'TOML'
[batch]
duration_s = 3.0
[tune]
parameters = ["controller.stance_kp 30 750 log", "controller.speed_gain 0.05 0.6"]
feet = ["B"]
terrains = 2
budget = 6
validation_terrains = 2
TOML

# start_tune OUT [ARGS]: tiny.toml tuned into OUT in the background (pid) until its third evaluation started
start_tune() {
  local out="$1"; shift
  "$hop" tune tiny.toml --out "$out" --threads 2 "$@" > "$out.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 600); do [ -e "$out/B/evals/0003" ] && break; sleep 0.05; done
}
# kill_and_resume OUT REF: the tune of start_tune killed with SIGKILL, resumed: the files of REF, a tune
# never stopped
kill_and_resume() {
  kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
  [ -e "$1/tune.csv" ] && say "the killed tune had finished already (no kill mid-way)"
  "$hop" tune tiny.toml --out "$1" --resume > "$1-resume.log" 2>&1 || say "resume: exit $? ($(tail -3 "$1-resume.log"))"
  for f in tune.csv B/best.toml B/validation/runs.csv; do
    cmp -s "$2/$f" "$1/$f" || say "$f of the killed and resumed tune differs from the uninterrupted one"
  done
  grep -q "(done before)" "$1-resume.log" || say "the resume re-ran every evaluation: $(head -3 "$1-resume.log")"
}
