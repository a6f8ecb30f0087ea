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
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
target/release/olley study init >"$work/s.json"
cli=() web=() pareto_cli="" pareto_web=""
for r in $(seq "$rounds"); do
  t0=$(date +%s.%N)
  target/release/olley study run "$work/s.json" --out "$work/cli-$r" 2>"$work/cli-$r.log" >/dev/null
  t1=$(date +%s.%N)
  cli+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
  pareto_cli=$(grep -o '[0-9]* Pareto designs' "$work/cli-$r.log" | grep -o '^[0-9]*')
  line=$(cd tests && node app.bench.mjs | grep '^{')
  web+=("$(echo "$line" | sed 's/.*"seconds":\([0-9.]*\).*/\1/')")
  pareto_web=$(echo "$line" | sed 's/.*"pareto":\([0-9]*\).*/\1/')
  echo "round $r: cli ${cli[-1]} s, browser ${web[-1]} s" >&2
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
mc=$(median "${cli[@]}")
mw=$(median "${web[@]}")
printf '{"figure":"browser_over_cli_study","rounds":%s,"cli_s":%.2f,"browser_s":%.2f,"ratio":%.3f,"pareto_cli":%s,"pareto_browser":%s}\n' \
  "$rounds" "$mc" "$mw" "$(awk -v a="$mc" -v b="$mw" 'BEGIN {print b / a}')" "$pareto_cli" "$pareto_web" | tee -a "$report"

if [ -z "${BENCH_NO_DOCS:-}" ]; then
  .venv/bin/python tools/bench_report.py "$report" docs/benchmarks.md
fi
