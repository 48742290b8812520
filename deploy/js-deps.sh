#!/usr/bin/env bash
# Installs the Node.js packages of tests/js (exact versions from its package-lock.json) unless they
# are already there: the MCAP reader, the Foxglove client and Playwright that check our output.
set -euo pipefail
cd "$(dirname "$0")/../tests/js"
command -v npm >/dev/null || { echo "js-deps: npm is missing; run deploy/install-deps.sh" >&2; exit 2; }
if [[ -f node_modules/.package-lock.json && node_modules/.package-lock.json -nt package-lock.json ]]; then
  echo "js-deps: tests/js/node_modules is up to date"
  exit 0
fi
echo "js-deps: npm ci in tests/js (node $(node --version))"
npm ci --no-audit --no-fund --loglevel=error
