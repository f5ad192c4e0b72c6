#!/usr/bin/env bash
# src/study/build_info.cmake on its own: the commit and dirty flag of a git work tree (clean,
# with a tracked file edited, after a commit; an untracked file is not dirt), the version, a
# source tree outside git, and a rerun that changes nothing leaves the file untouched.
# Usage: build_info_test.sh CMAKE SCRIPT
set -euo pipefail
cmake="$1"
script="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "build_info_test: $*"; exit 1; }
gen() {  # gen ROOT -> the generated source on stdout
  "$cmake" -DROOT="$1" -DOUT="$tmp/out.cpp" -DVERSION=9.8.7 -DGIT="$(command -v git || true)" \
    -P "$script"
  cat "$tmp/out.cpp"
}
expect() {  # expect ROOT COMMIT DIRTY
  local line
  line="$(gen "$1" | grep 'static const BuildInfo build')"
  [[ "$line" == *"{\"9.8.7\", \"$2\", $3}"* ]] || fail "$1: expected commit '$2' dirty $3, got: $line"
}

mkdir "$tmp/outside"
expect "$tmp/outside" "" false

command -v git >/dev/null || { echo "build_info_test: no git, only the outside case checked"; exit 0; }
repo="$tmp/repo"
git init -q "$repo"
git -C "$repo" -c user.name=t -c user.email=t@t commit -q --allow-empty -m one
echo a >"$repo/file"
git -C "$repo" add file
git -C "$repo" -c user.name=t -c user.email=t@t commit -q -m two
head="$(git -C "$repo" rev-parse --short=12 HEAD)"
expect "$repo" "$head" false
echo untracked >"$repo/new"
expect "$repo" "$head" false
before="$(stat -c %y "$tmp/out.cpp")"
sleep 1
expect "$repo" "$head" false
after="$(stat -c %y "$tmp/out.cpp")"
[[ "$before" == "$after" ]] || fail "an unchanged tree rewrote the source (so it recompiles)"
echo b >"$repo/file"
expect "$repo" "$head" true
git -C "$repo" -c user.name=t -c user.email=t@t commit -q -am three
next="$(git -C "$repo" rev-parse --short=12 HEAD)"
[[ "$next" != "$head" ]] || fail "no new commit"
expect "$repo" "$next" false
# A directory inside a work tree that is not its top (an exported tree in a repository): outside.
mkdir "$repo/sub"
expect "$repo/sub" "" false
echo "build_info_test: outside git, clean, untracked, dirty and a new commit all recorded right"
