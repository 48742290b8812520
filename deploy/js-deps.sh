#!/usr/bin/env bash
# Installs the Node.js packages of tests/js (exact versions from its package-lock.json) unless they
# are already there: the MCAP reader, the Foxglove client and Playwright that check our output.
# Without the registry it warns and the tests that need them skip with the reason; in CI
# (CI=true), where those checks must run, it fails instead.
set -euo pipefail
cd "$(dirname "$0")/../tests/js"
command -v npm >/dev/null || { echo "js-deps: npm is missing; run deploy/install-deps.sh" >&2; exit 2; }
if [[ -f node_modules/.package-lock.json && node_modules/.package-lock.json -nt package-lock.json ]]; then
  echo "js-deps: tests/js/node_modules is up to date"
  exit 0
fi
echo "js-deps: npm ci in tests/js (node $(node --version))"
if ! npm ci --no-audit --no-fund --loglevel=error; then
  rm -rf node_modules
  if [[ ${CI:-} == true ]]; then
    echo "js-deps: FAILED: npm ci could not install tests/js's packages, and CI must run the" \
         "@mcap/core, @foxglove/ws-protocol and Chromium checks: check that the npm registry is" \
         "reachable and its TLS certificate trusted (npm config get registry; NODE_EXTRA_CA_CERTS)" >&2
    exit 1
  fi
  # Everything else still builds and runs; the tests that need these packages say they skip.
  echo "js-deps: WARNING: npm ci failed (registry unreachable or untrusted TLS on this network?);" \
       "the @mcap/core, @foxglove/ws-protocol and Chromium checks will be skipped" >&2
fi
