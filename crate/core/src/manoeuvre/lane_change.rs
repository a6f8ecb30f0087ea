//! ISO 3888-1 double lane change with a closed-loop preview driver.
//!
//! Course (vehicle width W): section 1 15 m, lane width 1.1·W + 0.25; section 2 30 m
//! transition; section 3 25 m, width 1.2·W + 0.25, offset to the left; section 4 25 m
//! transition; section 5 15 m, width 1.3·W + 0.25, aligned with lane 1; section 6 15 m exit.
//! The lateral offset: the right boundaries of lanes 1 and 3 are 3.5 m apart (our reading of
//! the standard's figure; see docs/vehicle.md). The driver follows a cosine-blended centreline:
//! curvature feed-forward through the car's own steady-state gain, plus a preview correction of
//! the lateral error predicted one preview time ahead from the current heading and yaw rate
//! (a single-point preview driver in the manner of MacAdam's, with the vehicle's curvature in
//! the prediction so that feed-forward and feedback do not count the same curve twice).
//! The car is in the course when the body rectangle (axle to axle, overall width) stays inside
//! every gate.

use super::steer::lat_acc_gain;
use super::History;
use crate::math::{cos, sin};
use crate::vehicle::equations::Inputs;
use crate::vehicle::model::{ix, State};
use crate::vehicle::Vehicle;
use crate::Result;

/// One lateral transition of the reference path: y rises by `dy` over [x0, x0 + length] along
/// a cycloid, y = dy·(u − sin(2πu)/(2π)), whose curvature dy·2π·sin(2πu)/length² starts and
/// ends at zero (a driver needs no steering step) and peaks at ¼ and ¾.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transition {
    pub x0: f64,
    pub length: f64,
    pub dy: f64,
}

fn cycloid(u: f64) -> f64 {
    u - sin(std::f64::consts::TAU * u) / std::f64::consts::TAU
}

impl Transition {
    /// The transition across the gap [a, b] between two gates from `y0` to `y1`, as long as the
    /// corridors allow: it may begin inside the first gate and end inside the second as long as
    /// the path stays within `room_before` (m) of y0 at a and within `room_after` of y1 at b.
    fn across(a: f64, b: f64, y0: f64, y1: f64, room_before: f64, room_after: f64) -> Self {
        let dy = y1 - y0;
        let allowed = (room_before.min(room_after) / dy.abs().max(1e-9)).min(cycloid(0.45));
        // cycloid is increasing on [0, ½]: bisection for the fraction u reached at the gate.
        let (mut lo, mut hi) = (0.0, 0.45);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if cycloid(mid) < allowed {
                lo = mid
            } else {
                hi = mid
            }
        }
        let length = (b - a) / (1.0 - 2.0 * lo);
        Transition { x0: 0.5 * (a + b) - 0.5 * length, length, dy }
    }

    /// (y, dy/dx, d²y/dx²) contributed at x.
    fn at(&self, x: f64) -> (f64, f64, f64) {
        let u = (x - self.x0) / self.length;
        if u <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        if u >= 1.0 {
            return (self.dy, 0.0, 0.0);
        }
        let (sn, cs) = (sin(std::f64::consts::TAU * u), cos(std::f64::consts::TAU * u));
        let l = self.length;
        (self.dy * cycloid(u), self.dy * (1.0 - cs) / l, self.dy * std::f64::consts::TAU * sn / (l * l))
    }
}

/// The course and the driver's reference path through it.
#[derive(Clone, Copy, Debug)]
pub struct Course {
    pub widths: [f64; 3],
    /// Lane-3 centreline offset (m, left).
    pub offset: f64,
    /// Reference path: starts at `start_y` and makes two transitions.
    pub start_y: f64,
    pub transitions: [Transition; 2],
}

/// Section start positions (m) along x from the course entry.
pub const SECTIONS: [f64; 7] = [0.0, 15.0, 45.0, 70.0, 95.0, 110.0, 125.0];
/// How far the reference path keeps the body from the cones (m): room for tracking errors.
pub const PATH_MARGIN: f64 = 0.3;
/// Run-in before the course (m).
pub const RUN_IN: f64 = 30.0;

impl Course {
    /// The course for vehicle width W: lanes 1.1·W + 0.25, 1.2·W + 0.25, 1.3·W + 0.25. The
    /// reference path uses each lane's spare width: it leaves a lane from its side nearer the
    /// next one and arrives on the near side of the next, which keeps its curvature (and the
    /// lateral acceleration it asks for) as low as the gates allow.
    pub fn new(vehicle_width: f64) -> Self {
        Self::with_margin(vehicle_width, PATH_MARGIN)
    }

    /// [`Course::new`] with the reference path kept `margin` (m) from the cones.
    pub fn with_margin(vehicle_width: f64, margin: f64) -> Self {
        let widths = [1.1 * vehicle_width + 0.25, 1.2 * vehicle_width + 0.25, 1.3 * vehicle_width + 0.25];
        let offset = 3.5 + 0.5 * (widths[1] - widths[0]);
        let spare: [f64; 3] = std::array::from_fn(|i| (0.5 * (widths[i] - vehicle_width) - margin).max(0.0));
        // The path ends halfway between lane 5's centreline and its right side: the car
        // overshoots after the second transition, so part of the far side is kept for it.
        let (y0, y1, y2) = (-spare[0], offset + spare[1], -0.5 * spare[2]);
        let t1 = Transition::across(SECTIONS[1], SECTIONS[2], y0, y1, 2.0 * spare[0], 2.0 * spare[1]);
        let t2 = Transition::across(SECTIONS[3], SECTIONS[4], y1, y2, 2.0 * spare[1], 1.5 * spare[2]);
        Course { widths, offset, start_y: y0, transitions: [t1, t2] }
    }

    fn path(&self, x: f64) -> (f64, f64, f64) {
        let (a, b) = (self.transitions[0].at(x), self.transitions[1].at(x));
        (self.start_y + a.0 + b.0, a.1 + b.1, a.2 + b.2)
    }

    /// Reference path y at course position x (m).
    pub fn centreline(&self, x: f64) -> f64 {
        self.path(x).0
    }

    /// Curvature (1/m, + left) of the reference path at x.
    pub fn curvature(&self, x: f64) -> f64 {
        let (_, d1, d2) = self.path(x);
        let w = 1.0 + d1 * d1;
        d2 / (w * w.sqrt())
    }

    /// Lane (centre, half width) at x for the gated sections 1, 3, 5; `None` elsewhere.
    pub fn gate(&self, x: f64) -> Option<(f64, f64)> {
        if (SECTIONS[0]..=SECTIONS[1]).contains(&x) {
            Some((0.0, 0.5 * self.widths[0]))
        } else if (SECTIONS[2]..=SECTIONS[3]).contains(&x) {
            Some((self.offset, 0.5 * self.widths[1]))
        } else if (SECTIONS[4]..=SECTIONS[5]).contains(&x) {
            Some((0.0, 0.5 * self.widths[2]))
        } else {
            None
        }
    }
}

/// Result of a lane change.
#[derive(Clone, Debug)]
pub struct LaneChange {
    pub history: History,
    pub in_course: bool,
    /// Smallest distance (m) between the body and a gate boundary; negative when a cone is hit.
    pub min_clearance: f64,
    /// Course position (m) of the smallest clearance.
    pub worst_x: f64,
    pub peak_lat_acc: f64,
    pub peak_roll_deg: f64,
    pub peak_yaw_rate_deg_s: f64,
    /// The driver of this run.
    pub driver: Driver,
}

/// The driver's practice runs as (preview s, lead s, gain), the default first. ISO 3888-1 is
/// driven by a test driver after practice; one fixed setting is on a knife edge in this course
/// (0.5 s and 0.6 s of preview differ by 5–15 cm of clearance), and which suits a car depends on
/// its yaw response. The other four were picked on study designs from 0.1 to 2.2 deg/g understeer
/// (docs/vehicle.md, "Practised driver").
pub const PRACTICE: [(f64, f64, f64); 5] =
    [(0.6, 0.05, 7.0), (0.6, 0.1, 6.0), (0.6, 0.0, 8.0), (0.55, 0.15, 7.0), (0.65, 0.0, 5.0)];

/// The practice run `k` of [`PRACTICE`].
pub fn practice_driver(k: usize) -> Driver {
    let (preview, lead, gain) = PRACTICE[k];
    Driver { preview, lead, gain, ..Driver::default() }
}

/// Runs the double lane change at `speed` (m/s) as a practised driver does: the first run of
/// [`PRACTICE`] that stays inside the course, or else the one with the most clearance.
pub fn double_lane_change(veh: &Vehicle, speed: f64, vehicle_width: f64, dt: f64) -> Result<LaneChange> {
    let run = |k| double_lane_change_with(veh, speed, vehicle_width, dt, practice_driver(k));
    let mut best = run(0)?;
    for k in 1..PRACTICE.len() {
        if best.in_course {
            break;
        }
        let next = run(k)?;
        if next.min_clearance > best.min_clearance {
            best = next;
        }
    }
    Ok(best)
}

/// The path-following driver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Driver {
    /// Preview time of the lateral-error correction (s).
    pub preview: f64,
    /// How far ahead (s of travel) the feed-forward reads the path curvature: the lag from
    /// steering-wheel angle to lateral acceleration.
    pub lead: f64,
    /// Gain of the lateral-error correction relative to pure pursuit's 2·(L + K·V²)/l² (−): pure
    /// pursuit with the car's own steady-state steer per curvature, V²/(a_y/δ_H), in place of the
    /// kinematic i·L, so an understeering car gets the same loop gain as a neutral one.
    pub gain: f64,
    /// Distance the reference path keeps from the cones (m).
    pub margin: f64,
}

impl Default for Driver {
    fn default() -> Self {
        Driver { preview: 0.6, lead: 0.05, gain: 7.0, margin: PATH_MARGIN }
    }
}

/// [`double_lane_change`] with a given driver.
pub fn double_lane_change_with(
    veh: &Vehicle,
    speed: f64,
    vehicle_width: f64,
    dt: f64,
    driver: Driver,
) -> Result<LaneChange> {
    let preview_time = driver.preview;
    let course = Course::with_margin(vehicle_width, driver.margin);
    let mut x0 = veh.running_equilibrium(speed)?;
    x0[ix::POS] = -RUN_IN;
    x0[ix::POS + 1] = course.start_y;
    let gain = lat_acc_gain(veh, speed)?;
    let ld = (preview_time * speed).max(5.0);
    let k_fb = driver.gain * 2.0 * speed * speed / gain / (ld * ld);
    let mut input = |_t: f64, x: &State| {
        let (px, py, psi, r) = (x[ix::POS], x[ix::POS + 1], x[ix::EUL + 2], x[ix::OMEGA + 2]);
        let ff = course.curvature(px + driver.lead * speed) * speed * speed / gain;
        // Course angle of the velocity: heading plus sideslip.
        let course_angle = psi + x[ix::VEL + 1] / x[ix::VEL].abs().max(1.0);
        let predicted = py + ld * sin(course_angle) + 0.5 * (r / speed) * ld * ld;
        let fb = k_fb * (course.centreline(px + ld) - predicted);
        Inputs { steer: ff + fb, speed, ..Inputs::default() }
    };
    let duration = (RUN_IN + SECTIONS[6]) / speed;
    let mut clearance = f64::INFINITY;
    let mut worst_x = 0.0;
    let (mut pa, mut pr, mut py) = (0.0f64, 0.0f64, 0.0f64);
    let mut hist = History::new();
    let steps = (duration / dt).round() as usize;
    let (xf, xr) = (veh.corners[0].design_position().x, veh.corners[2].design_position().x);
    let half = 0.5 * vehicle_width;
    veh.simulate(&x0, dt, steps, &mut input, &mut |t, x, inp, frame| {
        hist.push(veh, t, x, inp, frame);
        let row = hist.rows.last().map(|r| (r[3], r[4], r[2])).unwrap_or_default();
        pa = pa.max(row.0.abs());
        pr = pr.max(row.1.abs());
        py = py.max(row.2.abs());
        let (sp, cp) = (sin(x[ix::EUL + 2]), cos(x[ix::EUL + 2]));
        for (bx, by) in [(xf, half), (xf, -half), (xr, half), (xr, -half)] {
            let (wx, wy) = (x[ix::POS] + bx * cp - by * sp, x[ix::POS + 1] + bx * sp + by * cp);
            if let Some((centre, lane_half)) = course.gate(wx) {
                let c = lane_half - (wy - centre).abs();
                if c < clearance {
                    clearance = c;
                    worst_x = wx;
                }
            }
        }
    })?;
    Ok(LaneChange {
        history: hist,
        in_course: clearance >= 0.0,
        min_clearance: clearance,
        worst_x,
        peak_lat_acc: pa,
        peak_roll_deg: pr,
        peak_yaw_rate_deg_s: py,
        driver,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::default::default_vehicle;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn course_is_sized_from_the_vehicle_width() {
        let c = Course::new(1.8);
        assert!((c.widths[0] - 2.23).abs() < 1e-12 && (c.widths[2] - 2.59).abs() < 1e-12);
        // The reference path keeps the body (1.8 m) inside every gate.
        for k in 0..=1250 {
            let x = 0.1 * k as f64;
            if let Some((centre, half)) = c.gate(x) {
                let room = half - 0.9 - (c.centreline(x) - centre).abs();
                // The margin, or all of a lane's spare width where that is less.
                assert!(room >= PATH_MARGIN.min(half - 0.9) - 1e-9, "x={x}: room {room}");
            }
        }
        // Using the lanes' spare width, a path 8 cm from the cones asks for a drivable lateral
        // acceleration at 100 km/h.
        let c = Course::with_margin(1.8, 0.08);
        let peak = (0..=1250).map(|k| c.curvature(0.1 * k as f64).abs()).fold(0.0, f64::max);
        println!("peak path curvature {peak:.5} 1/m: {:.2} m/s² at 100 km/h", peak * (100.0f64 / 3.6).powi(2));
        assert!(peak * (100.0f64 / 3.6).powi(2) < 8.0);
    }

    #[test]
    fn lane_change_runs_and_reports_finite_peaks() {
        let spec = default_vehicle();
        let veh = Vehicle::from_spec(&spec).unwrap();
        let r = double_lane_change(&veh, 100.0 / 3.6, spec.body.width, 2e-3).unwrap();
        assert!(r.peak_lat_acc > 2.0 && r.peak_lat_acc < 12.0);
        assert!(r.peak_roll_deg.is_finite() && r.peak_yaw_rate_deg_s.is_finite() && r.min_clearance.is_finite());
    }

    #[test]
    fn practice_keeps_the_first_clean_run_or_else_the_best_one() {
        // A car with more roll understeer in the rear (pivot axis dropped 70 mm outboard) that
        // the first setting drives into a cone: practice must find a run at least as good.
        let mut spec = default_vehicle();
        spec.rear.hardpoints.arm_pivot_outer[2] -= 0.07;
        let veh = Vehicle::from_spec(&spec).unwrap();
        let (v, w, dt) = (100.0 / 3.6, spec.body.width, 2e-3);
        let practised = double_lane_change(&veh, v, w, dt).unwrap();
        let runs: Vec<LaneChange> =
            (0..PRACTICE.len()).map(|k| double_lane_change_with(&veh, v, w, dt, practice_driver(k)).unwrap()).collect();
        assert!(!runs[0].in_course, "the test needs a car the first setting takes into a cone");
        let expected = match runs.iter().find(|r| r.in_course) {
            Some(first_clean) => first_clean,
            None => runs.iter().fold(&runs[0], |b, r| if r.min_clearance > b.min_clearance { r } else { b }),
        };
        assert_eq!(practised.driver, expected.driver);
        assert_eq!(practised.min_clearance, expected.min_clearance);
        assert!(practised.min_clearance >= runs[0].min_clearance);
        println!(
            "default preview clearance {:+.3} m; practised {:?}, {:+.3} m",
            runs[0].min_clearance, practised.driver, practised.min_clearance
        );
    }

    #[test]
    fn curvature_is_the_second_derivative_of_the_centreline() {
        let c = Course::new(1.8);
        let h = 1e-3;
        for x in [5.0, 20.0, 25.0, 30.0, 38.0, 57.0, 75.0, 80.0, 88.0, 100.0] {
            let y = |x: f64| c.centreline(x);
            let d1 = (y(x + h) - y(x - h)) / (2.0 * h);
            let d2 = (y(x + h) - 2.0 * y(x) + y(x - h)) / (h * h);
            let k = d2 / (1.0 + d1 * d1).powf(1.5);
            assert!((c.curvature(x) - k).abs() < 1e-5, "x={x}: {} vs {k}", c.curvature(x));
        }
        assert_eq!(c.curvature(-10.0), 0.0);
        assert_eq!(c.curvature(124.0), 0.0);
    }

    #[test]
    fn default_car_completes_the_lane_change_at_100_kmh_inside_the_course() {
        let spec = default_vehicle();
        let veh = Vehicle::from_spec(&spec).unwrap();
        let r = double_lane_change(&veh, 100.0 / 3.6, spec.body.width, 1e-3).unwrap();
        println!(
            "in course {} clearance {:.3} m peak ay {:.2} roll {:.2} yaw rate {:.2}",
            r.in_course, r.min_clearance, r.peak_lat_acc, r.peak_roll_deg, r.peak_yaw_rate_deg_s
        );
        assert!(r.in_course, "the default car leaves the course (clearance {:.3} m)", r.min_clearance);
        assert!(r.peak_lat_acc > 2.0 && r.peak_lat_acc < 12.0);
        assert!(r.peak_roll_deg.is_finite() && r.peak_yaw_rate_deg_s.is_finite());
    }
}
