"""Benchmark (not a test): time mode per simulated second, Olley against CommonRoad's multibody model.

    .venv/bin/python tools/bench_commonroad.py [--rounds R] [--olley-example PATH]

The manoeuvre for both: the ISO 7401 pulse steer at 80 km/h, 5 s record, steering pulse from
0.5 s, 0.3 s base width. Olley: `olley_core::manoeuvre::steer::steer_test` as the time-mode
evaluation runs it (the `sim_second` example prints its median thread CPU time per simulated
second). CommonRoad: `vehicle_dynamics_mb` of commonroad-vehicle-models (Althoff and Würsching,
"CommonRoad: Vehicle Models", 2020, section 6; 29 states), its parameter set 2, the classical
RK4 at a fixed 1 ms step, the steering rate as the input (a triangular road-wheel pulse of
1 degree); process CPU time per simulated second. The two alternate R times (default 3); the
medians and the ratio are printed as one JSON line.
"""

import argparse
import json
import math
import statistics
import subprocess
import time
from pathlib import Path

import numpy as np
from vehiclemodels.init_mb import init_mb
from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb

ROOT = Path(__file__).resolve().parents[1]
SPEED = 80.0 / 3.6
DURATION, DT = 5.0, 1e-3
START, WIDTH, PEAK = 0.5, 0.3, math.radians(1.0)


def steer_rate(t):
    """Rate of a triangular road-wheel pulse of base WIDTH and height PEAK from START (rad/s)."""
    s = t - START
    if 0.0 <= s < WIDTH / 2:
        return PEAK / (WIDTH / 2)
    if WIDTH / 2 <= s < WIDTH:
        return -PEAK / (WIDTH / 2)
    return 0.0


def commonroad_pulse():
    """One pulse-steer run; returns (process CPU seconds, final state) of the RK4 loop."""
    p = parameters_vehicle2()
    x = np.array(init_mb([0.0, 0.0, 0.0, SPEED, 0.0, 0.0, 0.0], p), dtype=float)
    f = lambda t, x: np.array(vehicle_dynamics_mb(x, [steer_rate(t), 0.0], p), dtype=float)
    steps = round(DURATION / DT)
    c = time.process_time()
    for k in range(steps):
        t = k * DT
        k1 = f(t, x)
        k2 = f(t + DT / 2, x + DT / 2 * k1)
        k3 = f(t + DT / 2, x + DT / 2 * k2)
        k4 = f(t + DT, x + DT * k3)
        x = x + DT / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    cpu = time.process_time() - c
    if not np.all(np.isfinite(x)):
        raise SystemExit("CommonRoad multibody model diverged")
    return cpu, x


def olley_pulse(example):
    out = subprocess.run([str(example), "5"], capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--olley-example", default=ROOT / "target" / "release" / "examples" / "sim_second")
    a = ap.parse_args()
    olley, other = [], []
    yaw = 0.0
    for _ in range(max(a.rounds, 1)):
        o = olley_pulse(a.olley_example)
        olley.append(o["ms_per_simulated_s"])
        cpu, x = commonroad_pulse()
        other.append(1e3 * cpu / DURATION)
        yaw = x[4]
    ms_o, ms_c = statistics.median(olley), statistics.median(other)
    print(
        json.dumps(
            {
                "figure": "time_mode_per_simulated_second",
                "manoeuvre": "pulse steer, 80 km/h, 5 s",
                "rounds": a.rounds,
                "olley_ms_per_simulated_s": round(ms_o, 3),
                "olley_time_step_ms": o["time_step_ms"],
                "commonroad_mb_rk4_1ms_ms_per_simulated_s": round(ms_c, 1),
                "commonroad_final_yaw_deg": round(math.degrees(yaw), 4),
                "ratio": round(ms_c / ms_o, 1),
            }
        )
    )


if __name__ == "__main__":
    main()
