#!/usr/bin/env bash
# The tier rule, checked: no module source names a third-party header (assimp, VTK, Qt,
# Eigen, nlohmann); modules go through common/ and thirdparty-wrappers/. Test code may use gtest.
set -euo pipefail
modules="$1"
bad=$(grep -rnE '#\s*include\s*[<"](assimp/|vtk|Q[A-Z]|Qt|Eigen/|nlohmann/)' "$modules" \
        --include='*.cpp' --include='*.h' --include='*.hpp' --include='*.c' || true)
if [ -n "$bad" ]; then
  echo "module sources that include third-party headers directly:"
  echo "$bad"
  exit 1
fi
echo "no module includes a third-party header ($(find "$modules" -name '*.cpp' -o -name '*.h' | wc -l) files checked)"
