#!/usr/bin/env bash
# scripts/new-module.sh NAME [DEST]: a working module folder made from modules/_template/, the
# placeholder names (tmpl-module, tmpl_module, TmplModule, "Tmpl module") replaced by NAME's.
# Without DEST it goes to modules/NAME and is added to modules/CMakeLists.txt (built in-tree);
# with DEST it is made there and builds alone against the installed SDK
# (docs/WRITING_A_MODULE.md, "In ten minutes").
set -euo pipefail
usage() { echo "usage: $0 NAME [DEST]   (NAME: lower case words joined by '-', e.g. scar-length)" >&2; exit 2; }
[ $# -ge 1 ] && [ $# -le 2 ] || usage
name="$1"
[[ "$name" =~ ^[a-z][a-z0-9]*(-[a-z0-9]+)*$ ]] || usage
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
template="$repo/modules/_template"
dest="${2:-$repo/modules/$name}"
if [ -e "$dest" ] && [ -n "$(ls -A "$dest" 2>/dev/null)" ]; then
  echo "$0: $dest exists and is not empty" >&2; exit 1
fi

snake="${name//-/_}"
camel=""; IFS=- read -ra words <<<"$name"
for w in "${words[@]}"; do camel+="${w^}"; done
title="${name//-/ }"; title="${title^}"

mkdir -p "$dest"
(cd "$template" && find . -type f ! -name '*~') | while read -r rel; do
  out="$dest/${rel//tmpl_module/$snake}"
  mkdir -p "$(dirname "$out")"
  # Longest placeholders first: TmplModule inside TmplModuleLogic, tmpl-module inside paths.
  sed -e "s/TmplModule/$camel/g" -e "s/tmpl_module/$snake/g" -e "s/tmpl-module/$name/g" \
      -e "s/Tmpl module/$title/g" "$template/$rel" >"$out"
done

if [ -z "${2:-}" ]; then
  grep -qx "add_subdirectory($name)" "$repo/modules/CMakeLists.txt" ||
    echo "add_subdirectory($name)" >>"$repo/modules/CMakeLists.txt"
  echo "made modules/$name (added to modules/CMakeLists.txt); build: PLANNER_TARGETS=\"module_$snake ${snake}_tests\" ./scripts/build.sh"
else
  echo "made $dest; build against the SDK: cmake -S $dest -B $dest/build -G Ninja -DCMAKE_PREFIX_PATH=SDK && cmake --build $dest/build"
fi
