#!/usr/bin/env bash
# Installs the JavaScript the 3-D viewer (view/) embeds: three.js, and
# esbuild that bundles it at build time, at the versions pinned in
# third_party/js/package-lock.json, from the npm registry into
# third_party/js/node_modules (ignored by git). Idempotent: runs `npm ci`
# only when node_modules does not match the lock file.
set -euo pipefail
js_dir="$(cd "$(dirname "$0")/../third_party/js" && pwd)"
stamp="$js_dir/node_modules/.kgrasp-lock"
if cmp -s "$js_dir/package-lock.json" "$stamp" 2>/dev/null; then
  exit 0
fi
echo "install_deps: installing three.js and esbuild into $js_dir/node_modules (npm ci)"
(cd "$js_dir" && npm ci --no-audit --no-fund --loglevel=error)
cp "$js_dir/package-lock.json" "$stamp"
