#!/usr/bin/env bash
# Data flows one way: base -> gridworld -> mdp -> agents -> study -> dataset -> published ->
# verify -> report -> cli. Fails, naming the file and the line, when a layer includes a higher
# one (or the renderer includes the statistics). Inside study the rooms run one way too: the
# build's facts (study/*.hpp) -> config -> trials -> store -> schedule -> ablation -> plan, with
# statistics beside them; a layer above study may include any of its rooms.
set -euo pipefail
src="$(cd "$(dirname "$0")/../src" && pwd)"
declare -A allowed=(
  [base]="base"
  [gridworld]="base gridworld"
  [mdp]="base gridworld mdp"
  [agents]="base gridworld mdp agents"
  [study]="base gridworld mdp agents study"
  [study/config]="base gridworld mdp agents study study/config"
  [study/trials]="base gridworld mdp agents study study/config study/trials"
  [study/store]="base gridworld mdp agents study study/config study/trials study/store"
  [study/schedule]="base gridworld mdp agents study study/config study/trials study/store
    study/schedule"
  [study/statistics]="base gridworld mdp agents study study/statistics"
  [study/ablation]="base gridworld mdp agents study study/config study/trials study/store
    study/schedule study/ablation"
  [study/plan]="base gridworld mdp agents study study/config study/trials study/store
    study/schedule study/ablation study/plan"
  [dataset]="base gridworld mdp agents study dataset"
  [published]="base gridworld mdp agents study published"
  [verify]="base gridworld mdp agents study dataset published verify"
  [report/figures]="base gridworld report/figures"
  [report]="base gridworld mdp agents study dataset published report/figures report"
  [cli]="base gridworld mdp agents study dataset published verify report/figures report cli"
)
# Sets `room` to the room of a path under src/: its layer, but report/figures and each folder
# of study apart (a file directly in study/ is in the room "study"). No subshell: it runs for
# every include.
room_of() {
  local path="$1" rest
  case "$path" in
    report/figures/*) room="report/figures" ;;
    study/*/*)
      rest="${path#study/}"
      room="study/${rest%%/*}"
      ;;
    *) room="${path%%/*}" ;;
  esac
}
bad=0
checked=0
while IFS= read -r file; do
  rel="${file#"$src"/}"
  room_of "$rel"
  layer="$room"
  [[ -n "${allowed[$layer]+x}" ]] || { echo "layers: $rel: not in any layer"; bad=1; continue; }
  while IFS=: read -r line inc; do
    target="${inc#*\"}"
    target="${target%%\"*}"
    room_of "$target"
    top="$room"
    # Above study, its rooms are one layer.
    [[ "$layer" != study* && "$top" == study/* ]] && top="study"
    ok=0
    for a in ${allowed[$layer]}; do [[ "$top" == "$a" ]] && ok=1; done
    if [[ $ok == 0 ]]; then
      echo "layers: $rel:$line includes $target, a layer above $layer"
      bad=1
    fi
    checked=$((checked + 1))
  done < <(grep -n '^#include "' "$file" || true)
done < <(find "$src" -name '*.cpp' -o -name '*.hpp' | sort)
echo "layers: $checked includes checked"
exit $bad
