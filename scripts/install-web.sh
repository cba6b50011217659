#!/usr/bin/env bash
# Installs the replay viewer's npm packages (docs/viewer.md) at the versions of
# web/package-lock.json: three (its build/three.cjs is copied into every replay) and
# playwright-core (drives chromium in the browser test), into build/web/node_modules, where the
# CMake build looks for them (PLAYFUL_WEB_MODULES), or into DIR/node_modules: a build folder
# BUILD finds them in BUILD/web. Needs node and npm (scripts/install-deps.sh installs them and
# calls this script). Idempotent: installs nothing when the lock file's versions are there.
#   install-web.sh [DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dest=${1:-$root/build/web}
command -v npm >/dev/null || { echo "error: npm not found (scripts/install-deps.sh installs it)" >&2; exit 1; }
if cmp -s "$root/web/package-lock.json" "$dest/package-lock.json" &&
   [ -f "$dest/node_modules/three/build/three.cjs" ] && [ -f "$dest/node_modules/playwright-core/package.json" ]; then
  echo "install-web: three and playwright-core are installed in $dest"
  exit 0
fi
mkdir -p "$dest"
cp "$root/web/package.json" "$root/web/package-lock.json" "$dest/"
echo "install-web: npm ci in $dest"
(cd "$dest" && npm ci --no-audit --no-fund --loglevel=error)
