//! Time mode per simulated second: the ISO 7401 pulse steer of the default car as the time-mode
//! evaluation runs it (80 km/h, 5 s record, the step the evaluation takes for it).
//! Run: `cargo run --release -p olley-core --example sim_second [-- N]` (N runs after one
//! warm-up, default 5); prints the median thread CPU time as one JSON line.
//! `tools/bench_commonroad.py` compares it with CommonRoad's multibody model.

use olley_core::manoeuvre::steer::{steer_test, SteerTest};
use olley_core::metrics::evaluate::EvalOptions;
use olley_core::metrics::time_steps::TimeSteps;
use olley_core::vehicle::default::default_vehicle;
use olley_core::vehicle::Vehicle;
use std::hint::black_box;

#[path = "common/cpu_clock.rs"]
mod cpu_clock;
use cpu_clock::thread_cpu;

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(5).max(1);
    let opts = EvalOptions::default();
    let mut veh = Vehicle::from_spec(&default_vehicle()).expect("default car");
    let dt = TimeSteps::for_vehicle(&mut veh, &opts).expect("time steps").pulse;
    let cfg = SteerTest { speed: opts.speed, target_lat_acc: opts.pulse_lat_acc, dt, ..SteerTest::default() };
    black_box(steer_test(&veh, &cfg, true).expect("pulse steer"));
    let mut cpu: Vec<f64> = (0..n)
        .map(|_| {
            let c = thread_cpu();
            black_box(steer_test(&veh, &cfg, true).expect("pulse steer"));
            thread_cpu() - c
        })
        .collect();
    cpu.sort_by(f64::total_cmp);
    let ms = 1e3 * cpu[n / 2];
    println!(
        "{{\"manoeuvre\":\"pulse steer\",\"simulated_s\":{},\"time_step_ms\":{:.2},\"cpu_ms\":{ms:.3},\
         \"ms_per_simulated_s\":{:.3}}}",
        cfg.duration,
        cfg.dt * 1e3,
        ms / cfg.duration
    );
}
