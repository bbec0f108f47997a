#!/usr/bin/env bash
# usage: run.sh FILE.mjs [ARGUMENT...]: runs a browser test file (NAME.test.mjs)
# with node's test runner, or a script such as the benchmark with node, after
# checking that what they need is here (see .ci/setup).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
missing=()
command -v node > /dev/null || missing+=("node (Debian: nodejs)")
[ -d "$here/node_modules/puppeteer-core" ] || missing+=("puppeteer-core (npm ci in test/browser)")
[ -x "${TOPOSIG_CHROMIUM:-/usr/bin/chromium}" ] || missing+=("chromium (Debian: chromium)")
[ -x "${TOPOSIG_FIREFOX:-/usr/bin/firefox-esr}" ] || missing+=("firefox-esr (Debian: firefox-esr)")
if [ ${#missing[@]} -gt 0 ]; then
  echo "the browser tests need: ${missing[*]}" >&2
  exit 1
fi
script=$1
shift
case $script in
  *.test.mjs) exec node --test --test-reporter=spec "$here/$script" "$@" ;;
  *) exec node "$here/$script" "$@" ;;
esac
