#!/usr/bin/env python3
"""tests/install/gen_man_test.py: scripts/gen-man on a fake hopbench whose help has the layouts CLI11
writes (a spec of exactly the column width less one, a spec too long for the column, flags with
Excludes:, choices, an extra option group, a footer), troff escapes, and a failing binary.

    gen_man_test.py SOURCE_DIR SCRATCH_DIR        exit 0 pass, 1 fail (each failed check named)
"""
import gzip
import os
import stat
import subprocess
import sys

src, scratch = sys.argv[1], sys.argv[2]
gen_man = os.path.join(src, "scripts", "gen-man")
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL: " + what, file=sys.stderr)


col = 30
def entry(spec, desc):  # CLI11's format_help: "  SPEC" padded to the column, else a new line
    name = "  " + spec
    if len(name) >= col:
        return name + "\n" + " " * col + desc
    return name.ljust(col) + desc


FOOTER = "Run 'hopbench SUBCOMMAND --help' for the flags of each subcommand."
TOP = "\n".join([
    "hopbench 9.8.7 \u2014 a test double of hopbench",
    "Usage: /some/where/hopbench [OPTIONS] SUBCOMMAND", "", "Options:",
    entry("-h,--help", "Print this help message and exit"),
    entry("--version", "Display program version information and exit"), "", "Subcommands:",
    entry("run", "run a batch"), entry("compare", "compare two batches"), "", FOOTER, ""])
RUN = "\n".join([
    "run a batch", "Usage: /some/where/hopbench run [OPTIONS] [CONFIG]", "", "Positionals:",
    entry("CONFIG FILE", "config file"), "", "Options:",
    entry("-h,--help", "Print this help message and exit"),
    entry("--resume Excludes: --force", "finish the missing runs"),
    entry("--force Excludes: --resume", ".starts with a dot, has a \\ backslash and \u03bc"),
    entry("--progress WHEN:{auto,always,never}", "progress line"),
    entry("--terrain-file FILE:NOT EMPTY ...", "a profile; repeatable"), "", "Aliases:",
    entry("--count INT", "the old name of --terrains"), "", FOOTER, ""])
COMPARE = "\n".join([
    "compare two batches", "Usage: /some/where/hopbench compare [OPTIONS] BASELINE_DIR CANDIDATE_DIR", "",
    "Positionals:", entry("BASELINE_DIR TEXT REQUIRED", "baseline"),
    entry("CANDIDATE_DIR TEXT REQUIRED", "candidate batch directory"), "", "Options:",
    entry("-h,--help", "Print this help message and exit"), entry("--alpha FLOAT", "significance level"), ""])
assert len("  CANDIDATE_DIR TEXT REQUIRED") == col - 1  # one space between spec and text

fake = os.path.join(scratch, "fake-hopbench")
os.makedirs(scratch, exist_ok=True)
with open(fake, "w") as f:
    f.write("#!%s\nimport sys, os\nif os.environ.get('FAKE_FAIL'): sys.exit(3)\n" % sys.executable)
    f.write("texts = %r\n" % {"--help": TOP, "run": RUN, "compare": COMPARE})
    f.write("a = sys.argv[1:]\n")
    f.write("if a == ['--version']: print('hopbench 9.8.7 (abc)')\n")
    f.write("else: sys.stdout.write(texts[a[0]])\n")
os.chmod(fake, os.stat(fake).st_mode | stat.S_IXUSR)

man, comp = os.path.join(scratch, "hopbench.1.gz"), os.path.join(scratch, "hopbench")
for p in (man, comp):
    if os.path.exists(p):
        os.remove(p)
r = subprocess.run([sys.executable, gen_man, fake, "--man", man, "--completion", comp, "--date", "2000-01-02"],
                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
check(r.returncode == 0, "gen-man exit status %d: %s" % (r.returncode, r.stderr))
page = gzip.open(man, "rt").read() if os.path.exists(man) else ""
lines = page.split("\n")


def after(line):  # the line after the first that equals `line`
    return lines[lines.index(line) + 1] if line in lines else None


check('.TH HOPBENCH 1 "2000-01-02" "hopbench 9.8.7" "User Commands"' in lines, ".TH line: version and date")
check(after(".SH NAME") == "hopbench \\- a test double of hopbench", "NAME: %r" % after(".SH NAME"))
check("\\fBhopbench compare\\fR [OPTIONS] BASELINE_DIR CANDIDATE_DIR" in lines, "SYNOPSIS of compare, program path replaced")
check(after("\\fICANDIDATE_DIR\\fR \\fITEXT REQUIRED\\fR") == "candidate batch directory",
      "a spec of the column width less one keeps its description apart")
check(after("\\fB\\-\\-progress\\fR \\fIWHEN:{auto,always,never}\\fR") == "progress line",
      "a spec too long for the column gets the description of the next line")
check(after("\\fB\\-\\-force\\fR \\fIExcludes: \\-\\-resume\\fR")
      == "\\&.starts with a dot, has a \\e backslash and \\[u03BC]", "troff escapes of a description")
check("\\fB\\-\\-count\\fR \\fIINT\\fR" in lines and "\\fBAliases:\\fR" in lines, "an extra option group is in the page")
check(page.count(FOOTER.replace("-", "\\-")) == 1, "the footer shared by every help is printed once")
check(".SS \"hopbench run\"" in lines and ".SS \"hopbench compare\"" in lines, "one subsection per subcommand")

# the completion, run in bash: choices after --progress, flags and the extra group's options after --
def complete(*words):
    script = ('source "$1"; shift; COMP_WORDS=(hopbench "$@"); COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 )); '
              '_hopbench; printf "%s\\n" "${COMPREPLY[@]}"')
    out = subprocess.run(["bash", "--norc", "--noprofile", "-c", script, "bash", comp] + list(words),
                         stdout=subprocess.PIPE, universal_newlines=True).stdout
    return sorted(w for w in out.split("\n") if w)


check(complete("c") == ["compare"], "completion of 'c': %r" % complete("c"))
check(complete("run", "--progress", "") == ["always", "auto", "never"], "completion of --progress")
check(complete("run", "--") == ["--count", "--force", "--help", "--progress", "--resume", "--terrain-file"],
      "completion of 'run --': %r" % complete("run", "--"))
check(complete("run", "--terrain-file", "") == [], "a value that is not a choice is left to file names")

# a binary that fails: exit 2, a message, nothing written
for p in (man, comp):
    os.remove(p)
r = subprocess.run([sys.executable, gen_man, fake, "--man", man, "--completion", comp],
                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                   env=dict(os.environ, FAKE_FAIL="1"))
check(r.returncode == 2 and "exited with 3" in r.stderr, "failing binary: exit %d, %r" % (r.returncode, r.stderr))
check(not os.path.exists(man) and not os.path.exists(comp), "failing binary: nothing written")

if failures:
    print("%d check(s) failed" % len(failures), file=sys.stderr)
    sys.exit(1)
print("gen-man: all checks passed")
