#!/usr/bin/env bash
# Installs the SDK from BUILD into a temporary prefix, builds the hello module against it
# alone, drops it into PLANNER_MODULE_PATH and runs it through planner-cli.
set -euo pipefail
build="$1"; src="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
# The SDK needs the libraries, which are in the runtime component (the package carries them).
cmake --install "$build" --prefix "$work/sdk" --component runtime >/dev/null
cmake --install "$build" --prefix "$work/sdk" --component sdk >/dev/null
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/sdk" >/dev/null
cmake --build "$work/build" >/dev/null
out="$(PLANNER_MODULE_PATH="$work/build/modules" "$build/bin/planner-cli" modules)"
echo "$out"
grep -q $'^hello\t0.1.0\tABI 1' <<<"$out"
printf '{"module":"hello","steps":[{"call":"hello","args":{"name":"surgeon"},"print":true}]}' > "$work/script.json"
PLANNER_MODULE_PATH="$work/build/modules" "$build/bin/planner-cli" run "$work/script.json" | tee "$work/out.txt"
grep -q '"greeting": "hello surgeon"' "$work/out.txt"
