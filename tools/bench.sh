#!/usr/bin/env bash
# `make bench`: every performance ratio of docs/benchmarks.md § Report in one run, each measured
# with its two sides alternated (A, B, A, B, ...) so that a change in machine load hits both, then
# written into that section (tools/bench_report.py). Expects the release CLI, the examples
# study_overhead, sim_second and bench_native, build/pkg/single and dist/ (the Makefile builds them).
#
#   tools/bench.sh [ROUNDS (default 3)]      BENCH_NO_DOCS=1 prints the report without writing docs
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
out=build/bench
mkdir -p "$out"
report=$out/report.jsonl
: >"$report"
ex=target/release/examples

echo "== study CPU against the sum of its evaluations measured alone ($rounds rounds)" >&2
"$ex/study_overhead" "$rounds" | tee -a "$report"

echo "== time mode per simulated second against CommonRoad's multibody model" >&2
.venv/bin/python tools/bench_commonroad.py --rounds "$((rounds * 3))" | tee -a "$report"

echo "== one evaluation, wasm32 in Chromium against native" >&2
node tools/bench-wasm.mjs --rounds "$((rounds * 3))" | grep '^{' | sed 's/^{/{"figure":"wasm_over_native",/' \
  | tee -a "$report"

echo "== the default study, browser (threads) against the CLI" >&2
node tools/bench-app.mjs --rounds "$rounds" | grep '^{' | sed 's/^{/{"figure":"browser_over_cli_study",/' \
  | tee -a "$report"

if [ -z "${BENCH_NO_DOCS:-}" ]; then
  .venv/bin/python tools/bench_report.py "$report" docs/benchmarks.md
fi
