#!/usr/bin/env bash
# Installs the Node tools of the tests and the report (the Khronos glTF
# validator, playwright-core for the report's browser checks, three.js and
# esbuild for the report's hypothesis browser, pinned in
# tools/node/package.json and package-lock.json) into tools/node/node_modules,
# then bundles three.js for the report (tools/node/three-bundle.mjs).
# Idempotent: does nothing when the pinned versions are installed and the
# bundle is newer than its inputs. Never
# fails the build: without node/npm, or when the registry cannot be reached, it
# says so and exits 0, and the tests that need the validator skip.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
dir="$root/tools/node"

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "node-tools: node or npm not found; glTF validator and browser tests will be skipped"
    echo "node-tools: (scripts/install-deps.sh installs Debian's nodejs and npm)"
    exit 0
fi

# Every dependency pinned in package.json must be installed at its version.
wanted=$(node -p "const d = require('$dir/package.json').dependencies;
    Object.keys(d).map(k => k + '@' + d[k]).join(' ')")
installed=$(node -p "const d = require('$dir/package.json').dependencies;
    Object.keys(d).map(k => { try { return k + '@' + require('$dir/node_modules/' + k +
        '/package.json').version } catch (e) { return '' } }).join(' ')" 2>/dev/null)
# The three.js bundle the report's hypothesis browser inlines: remade when
# missing or older than its entry, the bundler or the installed packages.
bundle() {
    local out="$dir/node_modules/.coniectura/three-browser.js"
    if [ -f "$out" ] && [ "$out" -nt "$root/reports/browser_assets/three-entry.js" ] &&
        [ "$out" -nt "$dir/three-bundle.mjs" ] && [ "$out" -nt "$dir/package-lock.json" ]; then
        return 0
    fi
    node "$dir/three-bundle.mjs" ||
        echo "node-tools: bundling three.js failed; reports will go without the hypothesis browser"
}

if [ -n "$installed" ] && [ "$installed" = "$wanted" ]; then
    echo "node-tools: $installed already installed"
    bundle
    exit 0
fi

echo "node-tools: installing $wanted into tools/node"
cd "$dir" || exit 0
if [ -f package-lock.json ]; then
    cmd=(npm ci)
else
    cmd=(npm install)
fi
if ! "${cmd[@]}" --no-audit --no-fund --loglevel=error; then
    echo "node-tools: '${cmd[*]}' failed (is the npm registry reachable?);" \
        "glTF validator and browser tests will be skipped"
    exit 0
fi
bundle
echo "node-tools: done"
