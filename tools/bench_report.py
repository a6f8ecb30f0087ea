"""Writes the JSON lines of tools/bench.sh into docs/benchmarks.md § Report (`make bench`).

    .venv/bin/python tools/bench_report.py build/bench/report.jsonl docs/benchmarks.md

The section between the two marker comments is replaced; the rest of the file is left alone.
"""

import json
import platform
import subprocess
import sys
from pathlib import Path

BEGIN = "<!-- make bench: begin -->"
END = "<!-- make bench: end -->"
# Targets of the performance work, as ratios (docs/benchmarks.md § Report).
TARGETS = {
    "study_cpu_over_lone_evaluations": "≤ 1.2",
    "time_mode_per_simulated_second": "≥ 100",
    "wasm_over_native": "≤ 2",
    "browser_over_cli_study": "≤ 1.3",
}


def machine():
    cpu = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    cores = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip() or "?"
    return f"{cpu}, {cores} cores, {platform.system()} {platform.machine()}"


def commit():
    r = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    return r.stdout.strip() or "unknown"


def rows(lines):
    for d in lines:
        f = d["figure"]
        if f == "study_cpu_over_lone_evaluations":
            yield (
                "default study's CPU on one thread (up to the verification) / sum of its evaluations alone",
                f"{d['study_1_thread_cpu_s']:.2f} s / {d['lone_evaluations_cpu_s']:.2f} s ({d['evaluations']} evaluations)",
                f"**{d['ratio_1_thread']:.3f}**",
                TARGETS[f],
            )
            yield (
                f"the same study on {d['threads']} threads (CPU of all threads) / sum of its evaluations alone",
                f"{d['study_cpu_s']:.2f} s / {d['lone_evaluations_cpu_s']:.2f} s (wall {d['study_wall_s']:.2f} s)",
                f"{d['ratio']:.3f}",
                "—",
            )
        elif f == "time_mode_per_simulated_second":
            yield (
                f"CommonRoad multibody model (RK4, 1 ms) / Olley time mode ({d['olley_time_step_ms']} ms), "
                f"CPU per simulated second, {d['manoeuvre']}",
                f"{d['commonroad_mb_rk4_1ms_ms_per_simulated_s']} ms / {d['olley_ms_per_simulated_s']} ms",
                f"**{d['ratio']}×**",
                TARGETS[f],
            )
        elif f == "wasm_over_native":
            same = "bit-identical" if d["bit_identical"] else "DIFFERENT results"
            yield (
                f"one {d['mode']} evaluation, wasm32 in Chromium / native (wall), {same}",
                f"{d['wasm_wall_ms']} ms / {d['native_wall_ms']} ms",
                f"**{d['wasm_over_native_wall']}×**",
                TARGETS[f],
            )
        elif f == "browser_over_cli_study":
            same = "byte-identical results.json" if d["identical"] else "DIFFERENT results.json"
            yield (
                f"default study, headless Chromium ({d['engine']}) / `olley study run` (process wall), {same}",
                f"{d['browser']['median']:.2f} s / {d['cli']['median']:.2f} s",
                f"**{d['ratio']:.2f}×**",
                TARGETS[f],
            )


def section(lines):
    rounds = max((d.get("rounds", 0) for d in lines), default=0)
    out = [
        BEGIN,
        f"Machine: {machine()}. Commit {commit()}. Printed by `make bench` (`tools/bench.sh`); each "
        f"ratio's two sides alternate, medians over the rounds (up to {rounds}).",
        "",
        "| ratio | A / B | median | target |",
        "|---|---|---|---|",
    ]
    out += [f"| {a} | {b} | {c} | {t} |" for a, b, c, t in rows(lines)]
    out.append(END)
    return "\n".join(out)


def main():
    report, doc = Path(sys.argv[1]), Path(sys.argv[2])
    lines = [json.loads(l) for l in report.read_text().splitlines() if l.strip()]
    text = doc.read_text()
    new = section(lines)
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        tail = rest.split(END, 1)[1]
        text = head + new + tail
    else:
        text = text.rstrip("\n") + "\n\n## Report (`make bench`)\n\n" + new + "\n"
    doc.write_text(text)
    print(new)


if __name__ == "__main__":
    main()
