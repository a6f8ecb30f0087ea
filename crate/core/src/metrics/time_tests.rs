//! The `time` mode against the `linear` mode (acceptance: within 3 % on every shared
//! metric for small inputs: pulse steer to 1 m/s², class-A road).

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use crate::iso::road::RoadClass;
use crate::metrics::evaluate::{evaluate, EvalOptions, Mode, RoadSpec};
use crate::vehicle::default::default_vehicle;

fn small_inputs(mode: Mode) -> EvalOptions {
    EvalOptions {
        mode,
        road: RoadSpec { class: RoadClass::A, ..RoadSpec::default() },
        pulse_lat_acc: 1.0,
        // ISO 4138 in its small-input limit: a large radius and a_y ≤ 0.2 m/s² (at 40 m the
        // steer angles are large and the default car's understeer grows quickly with a_y).
        constant_radius: 1000.0,
        gradient_fit_max: 0.2,
        double_lane_change: false,
        ..EvalOptions::default()
    }
}

#[test]
fn linear_and_time_modes_agree_within_three_percent_for_small_inputs() {
    // A damper with different compression and rebound slopes has a kink at zero velocity: it is
    // nonlinear at every amplitude (positively homogeneous), so no input is small enough for
    // the statistical linearisation to become exact (with the default dampers the spring
    // travels differ by 8-10 %). The small-input limit is taken with each damper's slopes set
    // to their mean, the coefficient the linear mode uses at small amplitude.
    let mut spec = default_vehicle();
    for d in [&mut spec.front.damper, &mut spec.rear.damper] {
        let c = 0.5 * (d.c2 + d.c3);
        (d.c1, d.c2, d.c3, d.c4) = (c, c, c, c);
    }
    let lin = evaluate(&spec, &small_inputs(Mode::Linear));
    let tim = evaluate(&spec, &small_inputs(Mode::Time));
    assert!(lin.valid, "{:?}", lin.reason);
    assert!(tim.valid, "{:?}", tim.reason);
    let mut worst = (String::new(), 0.0f64);
    for (id, &a) in &lin.metrics {
        let Some(&b) = tim.metrics.get(id) else { panic!("time mode lacks {id}") };
        // comfort_band is a class index, compared exactly below. The understeer gradient
        // K = δ_H/(i_s·a_y) − L/v² is a small difference of two terms of ≈ 3 deg/g each for
        // this nearly neutral car, so it is compared to 1 % of L/v² (0.03 deg/g) instead.
        if id == "comfort_band" {
            continue;
        }
        if id == "understeer_gradient_deg_per_g" {
            println!("{id:32} linear {a:12.5} time {b:12.5} abs {:.4} deg/g", (b - a).abs());
            assert!((b - a).abs() < 0.03, "understeer gradient: linear {a} vs ISO 4138 {b}");
            continue;
        }
        let rel = (b - a).abs() / a.abs().max(1e-12);
        println!("{id:32} linear {a:12.5} time {b:12.5} rel {:6.2} %", 100.0 * rel);
        if rel > worst.1 {
            worst = (id.clone(), rel);
        }
    }
    assert_eq!(lin.metrics["comfort_band"], tim.metrics["comfort_band"]);
    assert!(worst.1 < 0.03, "worst: {} differs by {:.2} %", worst.0, 100.0 * worst.1);
}

#[test]
fn time_mode_reports_the_lane_change_and_never_nan() {
    let spec = default_vehicle();
    let opts = EvalOptions { mode: Mode::Time, ..EvalOptions::default() };
    let e = evaluate(&spec, &opts);
    assert!(e.valid, "{:?}", e.reason);
    for id in ["dlc_peak_lat_acc", "dlc_peak_roll_deg", "dlc_peak_yaw_rate_deg_s", "dlc_in_course"] {
        assert!(e.metrics[id].is_finite(), "{id}");
    }
    let bad = EvalOptions { mode: Mode::Time, time_step: 0.05, ..EvalOptions::default() };
    let e = evaluate(&spec, &bad);
    assert!(!e.valid && e.reason.unwrap().contains("time_step"));
}

/// The time mode's own steps against every manoeuvre at 0.25 ms (twenty times finer than the
/// longest step): every metric within 0.5 %. The steps are chosen from the car's fastest
/// motions, not fitted to this car, so the check is independent of the choice.
#[test]
#[cfg_attr(target_arch = "wasm32", ignore = "a 0.25 ms run of every manoeuvre takes minutes in wasm32 tests")]
fn every_time_metric_is_within_half_a_percent_of_a_fine_step_run() {
    use crate::metrics::time_metrics::{time_metrics_at, TimeSteps};
    use crate::vehicle::Vehicle;
    let opts = EvalOptions { mode: Mode::Time, ..EvalOptions::default() };
    let mut veh = Vehicle::from_spec(&default_vehicle()).unwrap();
    let own = TimeSteps::for_vehicle(&mut veh, &opts).unwrap();
    // The steps are well above the fine reference, or the comparison would prove nothing.
    assert!(own.pulse >= 4e-3 && own.lane_change >= 4e-3 && own.ride >= 3e-3, "{own:?}");
    let coarse = time_metrics_at(&mut veh, &opts, &own).unwrap();
    let fine = time_metrics_at(&mut veh, &opts, &TimeSteps::uniform(2.5e-4)).unwrap();
    assert_eq!(coarse.len(), fine.len());
    for (id, &a) in &fine {
        let rel = (coarse[id] - a).abs() / a.abs().max(1e-12);
        println!("{id:32} 0.25 ms {a:12.5} own steps {:12.5} {:+.4} %", coarse[id], 100.0 * rel);
        assert!(rel <= 5e-3, "{id}: {} at {own:?} against {a} at 0.25 ms", coarse[id]);
    }
}

/// The steps follow the fastest motion: the tyre / driveline modes speed up as 1/u, so at half
/// the speed every step shrinks.
#[test]
fn the_steps_shrink_at_low_speed_and_never_exceed_the_option() {
    use crate::metrics::time_metrics::TimeSteps;
    use crate::vehicle::Vehicle;
    let mut veh = Vehicle::from_spec(&default_vehicle()).unwrap();
    let at = |veh: &mut Vehicle, kmh: f64, max: f64| {
        let opts = EvalOptions {
            mode: Mode::Time,
            speed: kmh / 3.6,
            time_step: max,
            double_lane_change: false,
            ..Default::default()
        };
        TimeSteps::for_vehicle(veh, &opts).unwrap()
    };
    let (fast, slow) = (at(&mut veh, 80.0, 5e-3), at(&mut veh, 40.0, 5e-3));
    assert!(slow.pulse < 0.7 * fast.pulse && slow.ride < 0.7 * fast.ride, "{fast:?} {slow:?}");
    let capped = at(&mut veh, 80.0, 1e-3);
    assert_eq!(capped, TimeSteps::uniform(1e-3));
}
