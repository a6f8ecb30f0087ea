//! Times the stages of one `time`-mode evaluation of the default car: each manoeuvre alone at
//! the step the time mode takes, the state derivative, and the whole evaluation.
//! Run: `nice -n 5 cargo run --release -p olley-core --example time_bench [-- N [eval]]` (N whole
//! evaluations, default 5; the medians of the thread CPU time and of the wall time are printed;
//! `eval`: only the whole evaluation, for a profiler).

use olley_core::manoeuvre::constant_radius::constant_radius_fit;
use olley_core::manoeuvre::lane_change::double_lane_change;
use olley_core::manoeuvre::road_run::{road_run, RoadRun, ROAD_COSINES};
use olley_core::manoeuvre::steer::{steer_test, SteerTest};
use olley_core::metrics::evaluate::{evaluate, EvalOptions, Mode};
use olley_core::metrics::time_metrics::{TimeSteps, DLC_SPEED, RIDE_SETTLE};
use olley_core::vehicle::default::default_vehicle;
use olley_core::vehicle::equations::Inputs;
use olley_core::vehicle::model::NX;
use olley_core::vehicle::Vehicle;
use std::hint::black_box;
use std::time::Instant;

#[path = "common/cpu_clock.rs"]
mod cpu_clock;
use cpu_clock::thread_cpu;

/// Median thread CPU time and median wall time (ms) of `n` calls of `f` after one warm-up call.
fn time<T>(label: &str, n: usize, mut f: impl FnMut() -> T) -> f64 {
    let _ = black_box(f());
    let (mut cpu, mut wall): (Vec<f64>, Vec<f64>) = (0..n)
        .map(|_| {
            let (t, c) = (Instant::now(), thread_cpu());
            black_box(f());
            ((thread_cpu() - c) * 1e3, t.elapsed().as_secs_f64() * 1e3)
        })
        .unzip();
    cpu.sort_by(f64::total_cmp);
    wall.sort_by(f64::total_cmp);
    let (c, w) = (cpu[n / 2], wall[n / 2]);
    println!("{label:<40} {c:>10.3} ms CPU {w:>10.3} ms wall (medians of {n})");
    c
}

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(5);
    let spec = default_vehicle();
    let opts = EvalOptions { mode: Mode::Time, ..EvalOptions::default() };
    if std::env::args().any(|a| a == "eval") {
        // Only the whole evaluation (for a profiler).
        time("evaluate (time, all metrics)", n, || evaluate(&spec, &opts));
        return;
    }
    let mut veh = Vehicle::from_spec(&spec).unwrap();
    let steps = TimeSteps::for_vehicle(&mut veh, &opts).unwrap();
    println!(
        "steps: pulse steer {:.3} ms, lane change {:.3} ms, road run {:.3} ms",
        steps.pulse * 1e3,
        steps.lane_change * 1e3,
        steps.ride * 1e3
    );
    time("step choice (two linearisations)", n, || TimeSteps::for_vehicle(&mut veh, &opts).unwrap());
    let x0 = veh.running_equilibrium(opts.speed).unwrap();
    let inp = Inputs { speed: opts.speed, steer: 0.01, ..Inputs::default() };
    let mut dx = [0.0; NX];
    let us = time("derivatives (x1000)", n, || {
        for _ in 0..1000 {
            black_box(veh.derivatives(black_box(&x0), &inp, &mut dx).unwrap());
        }
    });
    println!("  = {:.2} µs per state derivative", us);
    time("running_equilibrium", n, || veh.running_equilibrium(opts.speed).unwrap());
    let cfg =
        SteerTest { speed: opts.speed, target_lat_acc: opts.pulse_lat_acc, dt: steps.pulse, ..SteerTest::default() };
    time("pulse steer (ISO 7401)", n, || steer_test(&veh, &cfg, true).unwrap());
    time("constant radius (ISO 4138)", n, || {
        constant_radius_fit(&veh, opts.constant_radius, 4.0, opts.gradient_fit_max).unwrap()
    });
    let road = opts.road.two_track(0.5 * (veh.tracks.0 + veh.tracks.1)).unwrap();
    let band = (opts.road.band[0], opts.road.band[1]);
    let window = ROAD_COSINES as f64 / ((band.1 - band.0) * opts.speed);
    time("road run (settle + window)", n, || {
        let run =
            RoadRun { band, speed: opts.speed, duration: RIDE_SETTLE + window, dt: steps.ride, every: 1, seed: 1 };
        road_run(&veh, &road, &run).unwrap()
    });
    time("double lane change (ISO 3888-1)", n, || {
        double_lane_change(&veh, DLC_SPEED, veh.body_width, steps.lane_change).unwrap()
    });
    let e = evaluate(&spec, &opts);
    assert!(e.valid, "{:?}", e.reason);
    time("evaluate (time, all metrics)", n, || evaluate(&spec, &opts));
}
