#!/usr/bin/env bash
# Data flows one way: base -> gridworld -> mdp -> agents -> study -> dataset -> published ->
# verify -> report -> cli. Fails, naming the file and the line, when a layer includes a higher
# one (or the renderer includes the statistics).
set -euo pipefail
src="$(cd "$(dirname "$0")/../src" && pwd)"
declare -A allowed=(
  [base]="base"
  [gridworld]="base gridworld"
  [mdp]="base gridworld mdp"
  [agents]="base gridworld mdp agents"
  [study]="base gridworld mdp agents study"
  [dataset]="base gridworld mdp agents study dataset"
  [published]="base gridworld mdp agents study published"
  [verify]="base gridworld mdp agents study dataset published verify"
  [report/figures]="base gridworld report/figures"
  [report]="base gridworld mdp agents study dataset published report/figures report"
  [cli]="base gridworld mdp agents study dataset published verify report/figures report cli"
)
bad=0
checked=0
while IFS= read -r file; do
  rel="${file#"$src"/}"
  layer="${rel%%/*}"
  [[ "$rel" == report/figures/* ]] && layer="report/figures"
  [[ -n "${allowed[$layer]+x}" ]] || { echo "layers: $rel: not in any layer"; bad=1; continue; }
  while IFS=: read -r line inc; do
    target="${inc#*\"}"
    target="${target%%\"*}"
    top="${target%%/*}"
    [[ "$target" == report/figures/* ]] && top="report/figures"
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
