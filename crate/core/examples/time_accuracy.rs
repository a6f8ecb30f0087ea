//! The accuracy table of the time mode: every time-mode metric of the default car and four
//! variants at the steps the time mode takes, relative to all manoeuvres at 0.1 ms.
//! Run: `cargo run --release -p olley-core --example time_accuracy [-- [sweep dt_ms ...] [variant ...]]`
//! (variants: default; stiff and soft: spring rates ×1.3 and ×0.8; light: unsprung masses ×0.6;
//! fast: 100 km/h on a class-B road. `sweep`: every manoeuvre at each given step instead of the
//! time mode's own steps).

use olley_core::metrics::evaluate::{EvalOptions, Mode};
use olley_core::metrics::time_metrics::{time_metrics_at, TimeSteps};
use olley_core::vehicle::default::default_vehicle;
use olley_core::vehicle::Vehicle;
use olley_core::vehicle::VehicleSpec;
use std::collections::BTreeMap;

/// Reference step (s).
const REFERENCE: f64 = 1e-4;

/// A variant of the default car and its options.
fn variant(name: &str) -> (VehicleSpec, EvalOptions) {
    let mut spec = default_vehicle();
    let mut opts = EvalOptions { mode: Mode::Time, ..EvalOptions::default() };
    match name {
        "default" => {}
        "stiff" => {
            spec.front.spring.rate *= 1.3;
            spec.rear.spring.rate *= 1.3;
        }
        "soft" => {
            spec.front.spring.rate *= 0.8;
            spec.rear.spring.rate *= 0.8;
        }
        "light" => {
            spec.front.wheel.unsprung_mass *= 0.6;
            spec.rear.wheel.unsprung_mass *= 0.6;
        }
        // On class C at 100 km/h the default car lifts a rear wheel (3σ tyre load below zero).
        "fast" => {
            opts.speed = 100.0 / 3.6;
            opts.road.class = olley_core::iso::road::RoadClass::B;
        }
        _ => panic!("unknown variant {name}: default, stiff, soft, light or fast"),
    }
    (spec, opts)
}

/// The metrics at `steps` (the time mode's own by default); empty when the evaluation fails.
fn metrics(spec: &VehicleSpec, opts: &EvalOptions, steps: Option<TimeSteps>) -> BTreeMap<String, f64> {
    let mut veh = Vehicle::from_spec(spec).unwrap();
    let steps = steps.unwrap_or_else(|| TimeSteps::for_vehicle(&mut veh, opts).unwrap());
    time_metrics_at(&mut veh, opts, &steps).unwrap_or_else(|e| {
        println!("{steps:?}: {e}");
        BTreeMap::new()
    })
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let sweep: Vec<f64> = args.iter().filter_map(|s| s.parse().ok()).collect();
    let mut names: Vec<&str> =
        args.iter().filter(|s| s.parse::<f64>().is_err() && *s != "sweep").map(|s| s.as_str()).collect();
    if names.is_empty() {
        names = vec!["default", "stiff", "soft", "light", "fast"];
    }
    for name in names {
        let (spec, opts) = variant(name);
        let own = TimeSteps::for_vehicle(&mut Vehicle::from_spec(&spec).unwrap(), &opts).unwrap();
        let reference = metrics(&spec, &opts, Some(TimeSteps::uniform(REFERENCE)));
        let runs: Vec<(String, BTreeMap<String, f64>)> = if sweep.is_empty() {
            vec![(
                format!("{:.2}/{:.2}/{:.2} ms", own.pulse * 1e3, own.lane_change * 1e3, own.ride * 1e3),
                metrics(&spec, &opts, None),
            )]
        } else {
            sweep
                .iter()
                .map(|&ms| (format!("{ms} ms"), metrics(&spec, &opts, Some(TimeSteps::uniform(ms * 1e-3)))))
                .collect()
        };
        println!(
            "\n{name}: steps pulse/lane change/ride of the time mode {:.2}/{:.2}/{:.2} ms",
            own.pulse * 1e3,
            own.lane_change * 1e3,
            own.ride * 1e3
        );
        let head: Vec<String> = runs.iter().map(|(l, _)| format!("{l:>18}")).collect();
        println!("{:32} {:>12} {}", "metric", "0.1 ms", head.join(" "));
        let mut worst = vec![0.0f64; runs.len()];
        for (id, &a) in &reference {
            let row: Vec<String> = runs
                .iter()
                .zip(worst.iter_mut())
                .map(|((_, m), w)| {
                    let Some(&b) = m.get(id) else { return format!("{:>18}", "-") };
                    let rel = 100.0 * (b - a) / a.abs().max(1e-12);
                    *w = w.max(rel.abs());
                    format!("{rel:+17.4}%")
                })
                .collect();
            println!("{id:32} {a:12.5} {}", row.join(" "));
        }
        let worst: Vec<String> = worst.iter().map(|w| format!("{w:17.4}%")).collect();
        println!("{:32} {:>12} {}", "largest |deviation|", "", worst.join(" "));
    }
}
