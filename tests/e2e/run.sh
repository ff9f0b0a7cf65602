#!/usr/bin/env bash
# Builds the web app with Trunk (offline), serves dist/ on 127.0.0.1 and runs the real-browser
# test (smoke.mjs) in headless Chromium. Exits non-zero on any failure.
#
# Needs: trunk 0.21.14 and wasm-bindgen-cli of the version in Cargo.lock on PATH, the
# wasm32-unknown-unknown target, node + npm, /usr/bin/chromium, python3.
# Environment: E2E_PORT (default 8765), E2E_SKIP_BUILD=1 to test an existing dist/,
# E2E_MAX_GZIP (bytes, default 3500000) the largest allowed gzip size of the wasm (with the
# physics engine).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
port=${E2E_PORT:-8765}
max_gzip=${E2E_MAX_GZIP:-3500000}

if [ "${E2E_SKIP_BUILD:-0}" != "1" ]; then
  echo "== trunk build --release"
  trunk build --release
fi
wasm=$(ls dist/*_bg.wasm)
raw=$(stat -c %s "$wasm")
gz=$(gzip -9 -c "$wasm" | wc -c)
echo "== wasm: $raw bytes, $gz bytes gzip -9 (limit $max_gzip)"
if [ "$gz" -gt "$max_gzip" ]; then
  echo "FAIL: the wasm is larger than $max_gzip bytes gzipped" >&2
  exit 1
fi

echo "== the native physics run of the default kick (its digest, compared with the browser's)"
digest=$(cargo run -q --release -p kick-cli -- simulate --ball 0.17,-0.1 --direction 0 \
  --duration 1.2 --speed 1 --digest)
echo "native digest: $digest"

echo "== npm ci"
(cd tests/e2e && npm ci --no-audit --no-fund --loglevel=error)

echo "== serve dist/ on 127.0.0.1:$port"
log=$(mktemp)
python3 -m http.server "$port" --bind 127.0.0.1 -d dist >"$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; rm -f "$log"' EXIT
for _ in $(seq 1 50); do
  if python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/', timeout=1)" 2>/dev/null; then
    break
  fi
  sleep 0.1
done

echo "== browser test"
node tests/e2e/smoke.mjs "http://127.0.0.1:$port/" "$root/tests/e2e/out" "$digest"
