#!/usr/bin/env bash
# Installs everything Olley's build and tests need. Idempotent: each step checks before it acts.
# Versions are pinned here and in rust-toolchain files; nothing relies on a previous machine's state.
set -euo pipefail
cd "$(dirname "$0")/.."

NIGHTLY=$(cat tools/nightly-version)
# The CLI must equal the wasm-bindgen crate in Cargo.lock exactly; tools/wasm-bindgen-version pins both.
WASM_BINDGEN=$(cat tools/wasm-bindgen-version)

say() { echo "[install] $*"; }

if ! rustup target list --installed | grep -q '^wasm32-unknown-unknown$'; then
  say "rustup target add wasm32-unknown-unknown"; rustup target add wasm32-unknown-unknown
fi
if ! rustup toolchain list | grep -q "^$NIGHTLY"; then
  say "installing $NIGHTLY"
  rustup toolchain install "$NIGHTLY" --profile minimal -c rust-src -t wasm32-unknown-unknown
fi
if ! command -v wasm-bindgen >/dev/null || [ "$(wasm-bindgen --version | awk '{print $2}')" != "$WASM_BINDGEN" ]; then
  # --locked fails here: the registry lacks one pinned transitive version of the CLI's lockfile.
  say "cargo install wasm-bindgen-cli $WASM_BINDGEN"; cargo install wasm-bindgen-cli --version "$WASM_BINDGEN" --force
fi
if [ "${OLLEY_SKIP_BROWSER:-0}" != 1 ] && { [ ! -x /usr/bin/chromium ] || [ ! -x /usr/bin/chromedriver ]; }; then
  say "apt-get install chromium chromium-driver"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq chromium chromium-driver >/dev/null
fi
if [ -f web/package-lock.json ]; then
  if [ ! -d web/node_modules ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
    say "npm ci (web)"; (cd web && npm ci --no-audit --no-fund)
  fi
fi
say "ok"
