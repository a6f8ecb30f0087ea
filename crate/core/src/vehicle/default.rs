//! The embedded default vehicle: a C-segment front-wheel-drive sedan with McPherson front and
//! trailing-arm rear. Sources and reasoning for each number are in `docs/vehicle.md` and
//! `docs/kinematics.md`; the values lie in the usual ranges of a C-segment sedan.

use super::spec::*;

/// Name of the tyre property file shipped for the default car (`builtin:` prefix in [`TyreModel`]).
pub const DEFAULT_TIR: &str = "builtin:mf61_205_55r16";

fn bushing(radial: f64, axial: f64, conical: f64, torsional: f64) -> Bushing {
    Bushing { radial, axial, conical, torsional }
}

fn tyre() -> TyreSpec {
    // 205/55 R16: unloaded radius 16·25.4/2 + 0.55·205 mm = 316.5 mm; radial stiffness 220 kN/m.
    TyreSpec {
        model: TyreModel::MagicFormula { tir: DEFAULT_TIR.to_string() },
        unloaded_radius: 0.3165,
        vertical_stiffness: 220e3,
        vertical_damping: 100.0,
        inflation_pressure: None,
    }
}

/// The reference car of the default study.
pub fn default_vehicle() -> VehicleSpec {
    VehicleSpec {
        version: VEHICLE_FILE_VERSION,
        name: "Olley reference C-segment sedan (FWD, McPherson / trailing arm)".into(),
        body: Body {
            mass: 1200.0,
            // 59/41 static split on a 2.62 m wheelbase (sprung CG 1.080 m behind the front axle);
            // CG height 0.55 m. With 60/40 the light rear lifted a wheel (3σ) on the class-C road.
            cg: [-1.080, 0.0, 0.55],
            ixx: 480.0,
            iyy: 1900.0,
            izz: 2050.0,
            ixz: 0.0,
            width: 1.78,
        },
        front: FrontAxle {
            hardpoints: McPhersonHardpoints {
                lca_front: [0.200, 0.370, 0.160],
                lca_rear: [-0.250, 0.390, 0.170],
                lca_outer: [0.010, 0.720, 0.140],
                strut_top: [-0.060, 0.580, 0.840],
                strut_lower: [-0.025, 0.665, 0.440],
                tierod_inner: [-0.150, 0.345, 0.2075],
                tierod_outer: [-0.140, 0.680, 0.190],
                wheel_centre: [0.000, 0.770, 0.298],
                spindle_inner: [0.000, 0.670, 0.298],
                spring_lower: [-0.0333, 0.6448, 0.535],
                spring_upper: [-0.0548, 0.5927, 0.780],
                arb_link_lower: [-0.035, 0.640, 0.230],
                arb_link_upper: [-0.0285, 0.6565, 0.480],
            },
            right: None,
            bushings: McPhersonBushings {
                lca_front: bushing(5.0e6, 0.5e6, 1150.0, 60.0),
                lca_rear: bushing(1.5e6, 0.4e6, 600.0, 60.0),
                strut_top: bushing(1.5e6, 0.8e6, 600.0, 10.0),
            },
            spring: Spring {
                rate: 26e3,
                bump_stop: Stop { clearance: 0.070, rate: 50e3, progression: 0.010 },
                rebound_stop: Stop { clearance: 0.090, rate: 100e3, progression: 0.005 },
            },
            damper: PiecewiseDamper { c1: 800.0, c2: 1800.0, c3: 4000.0, c4: 1500.0, v1: -0.10, v2: 0.10 },
            anti_roll_bar: AntiRollBar { torsional_stiffness: 600.0, lever_arm: 0.20 },
            wheel: Wheel { unsprung_mass: 40.0, spin_inertia: 0.9, tyre: tyre() },
            static_toe: 0.0,
            static_camber: (-0.5f64).to_radians(),
        },
        rear: RearAxle {
            hardpoints: TrailingArmHardpoints {
                arm_pivot_inner: [-2.210, 0.250, 0.300],
                arm_pivot_outer: [-2.180, 0.600, 0.300],
                wheel_centre: [-2.620, 0.765, 0.305],
                spindle_inner: [-2.620, 0.665, 0.305],
                spring_lower: [-2.580, 0.550, 0.260],
                spring_upper: [-2.580, 0.550, 0.460],
                damper_lower: [-2.600, 0.640, 0.250],
                damper_upper: [-2.660, 0.620, 0.640],
                arb_link_lower: [-2.350, 0.550, 0.280],
                arb_link_upper: [-2.350, 0.550, 0.450],
            },
            right: None,
            bushings: TrailingArmBushings {
                // Radially stiff pivots (6 kN/mm): a trailing arm's lateral-force compliance steer
                // is toe-out of the loaded wheel (oversteer), kept to 0.065 deg/kN.
                arm_pivot_inner: bushing(6.0e6, 1.0e6, 1000.0, 60.0),
                arm_pivot_outer: bushing(6.0e6, 1.0e6, 1000.0, 60.0),
            },
            spring: Spring {
                rate: 30e3,
                bump_stop: Stop { clearance: 0.070, rate: 50e3, progression: 0.010 },
                rebound_stop: Stop { clearance: 0.100, rate: 100e3, progression: 0.005 },
            },
            damper: PiecewiseDamper { c1: 700.0, c2: 1500.0, c3: 3500.0, c4: 1300.0, v1: -0.10, v2: 0.10 },
            anti_roll_bar: AntiRollBar { torsional_stiffness: 250.0, lever_arm: 0.20 },
            wheel: Wheel { unsprung_mass: 35.0, spin_inertia: 0.9, tyre: tyre() },
            static_toe: (0.1f64).to_radians(),
            static_camber: (-1.0f64).to_radians(),
        },
        // 54 mm of rack per steering-wheel turn, about 15:1 overall with a 0.14 m steering arm.
        // Steering system 60 N·m/rad (1.05 N·m/deg) at the steering wheel with the wheel held: an
        // EPS torsion bar (≈ 2 N·m/deg, little assist on centre at road speed) in series with the
        // intermediate shaft, rack mounts and tie rods (≈ 2 N·m/deg); ≈ 245 N·m/deg at the road
        // wheels. It gives most of the car's 1.8 deg/g understeer, as in production cars.
        steering: Steering { rack_gain: 0.0086, rack_limit: 0.075, column_stiffness: Some(60.0) },
        driveline: Driveline { driven_axle: DrivenAxle::Front, speed_controller_gain: 2000.0 },
        seat: Seat { driver: [-1.250, 0.370, 0.500] },
    }
}
