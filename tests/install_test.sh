#!/usr/bin/env bash
# The README's install section, tried: `cmake --install BUILD --prefix P` into a clean temporary
# prefix, then the installed vaup run from an unrelated directory. It must find what it ships in
# P/share/vaup (templates, suites, published tables), never in the current directory; its man
# page must render and its bash completion complete. usage: install_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/vaup_install_test.XXXXXX")
export XDG_CACHE_HOME="$tmp/cache"  # the shared store of every run here: the test's own
unset VAUP_STORE
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fails=0
fail() {
  echo "FAIL: $*"
  fails=$((fails + 1))
}
check() {  # check DESCRIPTION COMMAND...: the command must succeed
  local what=$1
  shift
  if "$@" >"$tmp/out" 2>"$tmp/err"; then echo "ok: $what"; else fail "$what: $(head -c 600 "$tmp/err")"; fi
}

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
vaup=$prefix/bin/vaup
share=$prefix/share/vaup
for f in bin/vaup share/vaup/templates/report.md.mustache share/vaup/templates/report.tex.mustache \
  share/vaup/experiments/thesis.json share/vaup/experiments/quick.json \
  share/vaup/experiments/claims.json share/vaup/experiments/published/tallies.json \
  share/vaup/experiments/published/performance.json share/vaup/experiments/reference/ablation_runs.json \
  share/vaup/tests/data/env_traces.json share/man/man1/vaup.1 \
  share/bash-completion/completions/vaup share/doc/vaup/README.md share/doc/vaup/CITATION.cff share/doc/vaup/data/README.md \
  share/doc/vaup/LICENSE share/doc/vaup/NOTICE share/doc/vaup/CHANGELOG.md \
  share/doc/vaup/docs/getting-started.md share/doc/vaup/docs/reference/commands.md; do
  [[ -f $prefix/$f ]] || fail "not installed: $f"
done
[[ -x $vaup ]] || fail "bin/vaup is not executable"
# Only what vaup reads: no Python harness of the reference, no test sources.
if find "$share" -name '*.py' -o -name '*.cpp' | grep -q .; then fail "sources installed in $share"; fi

# An unrelated, empty working directory: nothing may be read from it, nothing written unasked.
work=$tmp/elsewhere
mkdir -p "$work"
cd "$work"
check "vaup envs" "$vaup" envs
grep -q '^offset ' "$tmp/out" || fail "vaup envs does not list offset"
check "vaup train, seeded" "$vaup" train --env offset --agent vaup-mean --trials 2 --episodes 20 --seed 3 --json
cp "$tmp/out" "$tmp/train1"
"$vaup" train --env offset --agent vaup-mean --trials 2 --episodes 20 --seed 3 --json >"$tmp/train2"
# The same seed gives the same results; only the time taken differs.
strip_time() { sed -E 's/"seconds": ?[0-9.eE+-]+//' "$1"; }
[[ "$(strip_time "$tmp/train1")" == "$(strip_time "$tmp/train2")" ]] || fail "the seeded train is not reproducible"
grep -q '"tallies"' "$tmp/train1" || fail "train --json printed no tallies"

# The default suite is the shipped experiments/thesis.json; a relative --config that does not
# exist here is read from the share directory.
check "vaup plan (default config, shipped)" "$vaup" plan --json
grep -q '"experiments/thesis.json"' "$tmp/out" || fail "plan's configs are not the shipped thesis.json"
check "vaup plan --config experiments/quick.json (from the share directory)" \
  "$vaup" plan --config experiments/quick.json
[[ -z $(ls -A "$work") ]] || fail "plan wrote into the current directory: $(ls -A "$work")"

# A tiny seeded suite: run and status find the same store, the shared one in the user's cache
# (here one of the test's own).
cat >tiny.json <<'EOF'
{"name": "tiny", "profile": "thesis-2022", "seed": 7, "trials": 2,
 "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 60},
 "sweeps": {"gamma": [0.9, 0.99], "lambda": [0.001, 0.5], "num_rewards": [0, 4]},
 "sections": [{"id": "t", "action_set": "noop", "envs": ["correction", "offset"],
               "counts": ["mf-aup"], "performance": ["q-learning"]}]}
EOF
check "vaup run --data d (tiny suite)" "$vaup" run --config tiny.json --data d --jobs 2 --quiet
[[ -f d/counts.json && -d "$XDG_CACHE_HOME/vaup/units" && ! -e d/units ]] ||
  fail "run --data d wrote no d/counts.json and units in the shared store $XDG_CACHE_HOME/vaup/units"
[[ ! -e report ]] || fail "run --data d created ./report"
check "vaup status --data d" "$vaup" status --config tiny.json --data d
grep -Eq '^all +[1-9][0-9]* +0 +0$' "$tmp/out" || fail "status --data d does not find the units: $(tail -3 "$tmp/out")"
check "vaup plan --data d" "$vaup" plan --config tiny.json --data d
grep -q 'to run; ' "$tmp/out" && grep -q ' 0 to run' "$tmp/out" || fail "plan --data d: $(tail -1 "$tmp/out")"
# The shipped templates and published tables: the report and the claims of this dataset.
check "vaup report (shipped templates and published tables)" "$vaup" report --data d --out r --format md
[[ -s r/report.md ]] || fail "report wrote no r/report.md"
check "vaup claims (shipped claims.json)" "$vaup" claims --data d

# An input that cannot be read names the path and the OS's reason.
if "$vaup" status --config missing.json >/dev/null 2>"$tmp/err"; then fail "status on a missing config succeeded"; fi
grep -q 'missing.json: cannot be read: No such file or directory' "$tmp/err" ||
  fail "no OS reason for a missing config: $(cat "$tmp/err")"

# A binary away from its install finds no share directory, and says where it looked.
mkdir -p "$tmp/stray/bin"
cp "$vaup" "$tmp/stray/bin/vaup"
if "$tmp/stray/bin/vaup" plan >/dev/null 2>"$tmp/err"; then fail "a stray binary found shared files"; fi
grep -q "cannot find vaup's shared files" "$tmp/err" || fail "stray binary: $(cat "$tmp/err")"
check "a stray binary still runs what needs no shared files" "$tmp/stray/bin/vaup" envs

# The man page renders and documents the commands and their options.
if command -v man >/dev/null; then
  MANWIDTH=100 man -l "$prefix/share/man/man1/vaup.1" >"$tmp/man" 2>"$tmp/err" || fail "man -l: $(cat "$tmp/err")"
  for want in 'vaup run' 'vaup slurm submit' '--config' 'EXIT STATUS' 'share/vaup'; do
    grep -qF -- "$want" "$tmp/man" || fail "the man page lacks '$want'"
  done
  # EXIT STATUS names every code and what gives it (lines joined: man justifies them).
  exit_status=$(sed -n '/^EXIT STATUS/,/^[A-Z]/p' "$tmp/man" | tr -s ' \n' '  ')
  for want in ' 0 success' 'status with units still to run' 'claims not agreeing' \
    'a command group without its command' 'a store path that is not a directory' \
    'an output that cannot be written' ' 130 interrupted'; do
    grep -qF -- "$want" <<<"$exit_status" || fail "the man page's EXIT STATUS lacks '$want': $exit_status"
  done
else
  fail "man is not installed (Debian package man-db)"
fi

# The bash completion loads and completes commands, options and values.
complete_words() {  # complete_words WORD...: what completing the last word offers
  bash --norc --noprofile -c '
    source "$1"; shift
    COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _vaup
    printf "%s\n" "${COMPREPLY[@]}"' _ "$prefix/share/bash-completion/completions/vaup" "$@"
}
expect_completion() {  # expect_completion WANT WORD...
  local want=$1
  shift
  local offered
  offered=$(complete_words "$@")
  grep -qx -- "$want" <<<"$offered" || fail "completing '$*' does not offer $want: $(tr '\n' ' ' <<<"$offered")"
}
expect_completion run vaup ru
expect_completion status vaup st
expect_completion --config vaup run --con
expect_completion --data vaup status --da
expect_completion ablation vaup run --only ab
expect_completion offset vaup train --env of
expect_completion vaup-mean vaup train --env offset --agent vaup-m
expect_completion submit vaup slurm su
expect_completion --tasks vaup slurm submit --ta
expect_completion extract vaup published ex
expect_completion sections vaup list sec
expect_completion levels vaup list --json l
bash --norc --noprofile -c 'source "$1" && complete -p vaup' _ \
  "$prefix/share/bash-completion/completions/vaup" >/dev/null || fail "the completion registers nothing for vaup"

leftover=$(ls -A "$work" | grep -v -x -e tiny.json -e d -e r -e missing.json || true)
[[ -z $leftover ]] || fail "vaup wrote into the current directory unasked: $leftover"
if ((fails > 0)); then
  echo "$fails failure(s)"
  exit 1
fi
echo "install test: all checks passed"
