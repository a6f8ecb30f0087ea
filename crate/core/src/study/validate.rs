//! Validation of a study file before any evaluation, and its resolution into a [`Study`]: ids
//! become typed accessors, display units become SI, constraint groups come from the catalog.
//! Every problem found is reported (not only the first), each naming its field path, so the
//! browser can show all of them at their fields.

use super::file::{ConstraintHandling, Optimizer, StudyFile, StudyMode};
use super::metric_ids::{metric_available, metric_group};
use super::variables::{catalog, find, Sign, VariableDef};
use crate::metrics::MetricGroup;
use crate::vehicle::VehicleSpec;
use crate::OlleyError;

/// An enabled design variable, resolved: bounds and reference in SI.
#[derive(Clone)]
pub struct ResolvedVariable {
    /// Index in the study file's `variables` list.
    pub file_index: usize,
    pub def: VariableDef,
    pub lower: f64,
    pub upper: f64,
    pub reference: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedObjective {
    pub metric: String,
    pub absolute: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedConstraint {
    pub metric: String,
    /// −∞ when the file gives no lower bound.
    pub lower: f64,
    /// +∞ when the file gives no upper bound.
    pub upper: f64,
    pub target: f64,
    pub group: MetricGroup,
}

/// A validated study, ready to run.
#[derive(Clone)]
pub struct Study {
    pub file: StudyFile,
    pub vehicle: VehicleSpec,
    /// Enabled variables only, in file order.
    pub variables: Vec<ResolvedVariable>,
    pub objectives: Vec<ResolvedObjective>,
    pub constraints: Vec<ResolvedConstraint>,
    /// Evaluation speed (m/s).
    pub speed: f64,
}

/// Validates a study file and resolves it; `Err` holds every problem found.
pub fn validate(file: &StudyFile) -> Result<Study, Vec<OlleyError>> {
    let mut errs = Vec::new();
    if file.version != super::file::STUDY_FILE_VERSION {
        errs.push(OlleyError::validation(
            "version",
            format!(
                "unsupported study-file version {} (this Olley reads {})",
                file.version,
                super::file::STUDY_FILE_VERSION
            ),
        ));
    }
    let vehicle = file.vehicle.spec();
    // The vehicle as a file: a negative mass is named here, not as every DOE design failing.
    if let Err(e) = crate::vehicle::validate::validate_file(&vehicle) {
        errs.push(match e {
            OlleyError::Validation { path, message } => OlleyError::validation(format!("vehicle.{path}"), message),
            e => OlleyError::validation("vehicle", e.to_string()),
        });
    }
    if !(file.speed_kmh.is_finite() && file.speed_kmh > 0.0 && file.speed_kmh <= 300.0) {
        errs.push(OlleyError::validation("speed_kmh", format!("{} km/h is not a speed in (0, 300]", file.speed_kmh)));
    }
    let variables = variables(file, &vehicle, &mut errs);
    let objectives = objectives(file, &mut errs);
    let constraints = constraints(file, &mut errs);
    penalty_and_algorithm(file, &mut errs);
    if !errs.is_empty() {
        return Err(errs);
    }
    Ok(Study { file: file.clone(), vehicle, variables, objectives, constraints, speed: file.speed_kmh / 3.6 })
}

/// [`validate`] for callers that want one error: the first, with a count of the others.
pub fn validate_one(file: &StudyFile) -> Result<Study, OlleyError> {
    validate(file).map_err(|mut errs| {
        let n = errs.len();
        match errs.swap_remove(0) {
            OlleyError::Validation { path, message } if n > 1 => OlleyError::validation(
                path,
                format!("{message} (and {} more problem{})", n - 1, if n > 2 { "s" } else { "" }),
            ),
            e => e,
        }
    })
}

fn variables(file: &StudyFile, vehicle: &VehicleSpec, errs: &mut Vec<OlleyError>) -> Vec<ResolvedVariable> {
    let cat = catalog();
    let mut out = Vec::new();
    for (i, v) in file.variables.iter().enumerate() {
        let at = |field: &str| format!("variables[{i}].{field}");
        let Some(k) = find(&cat, &v.id) else {
            errs.push(OlleyError::validation(at("id"), format!("unknown design variable '{}'", v.id)));
            continue;
        };
        if file.variables[..i].iter().any(|w| w.id == v.id) {
            errs.push(OlleyError::validation(at("id"), format!("'{}' is listed twice", v.id)));
        }
        let def = &cat[k];
        let n0 = errs.len();
        check_variable(v, def, vehicle, &at, errs);
        if errs.len() == n0 && v.enabled {
            let reference = def.accessor.get(vehicle);
            let (lower, upper) = (def.unit.to_si(v.lower), def.unit.to_si(v.upper));
            // The exact vehicle value stays feasible even if a unit round trip moves a bound by an ulp.
            let (lower, upper) = (lower.min(reference), upper.max(reference));
            out.push(ResolvedVariable { file_index: i, def: def.clone(), lower, upper, reference });
        }
    }
    if errs.is_empty() && out.is_empty() {
        errs.push(OlleyError::validation("variables", "no design variable is enabled"));
    }
    out
}

fn check_variable(
    v: &super::file::Variable,
    def: &VariableDef,
    vehicle: &VehicleSpec,
    at: &dyn Fn(&str) -> String,
    errs: &mut Vec<OlleyError>,
) {
    let sym = def.unit.symbol();
    if let Some(u) = &v.unit {
        if u != sym {
            errs.push(OlleyError::validation(at("unit"), format!("'{}' is given in {sym}, not {u}", v.id)));
        }
    }
    for (name, x) in [("lower", v.lower), ("upper", v.upper)] {
        if !x.is_finite() {
            errs.push(OlleyError::validation(at(name), "must be a finite number"));
        }
    }
    if v.lower > v.upper {
        errs.push(OlleyError::validation(
            at("lower"),
            format!("lower bound {} {sym} is above the upper bound {} {sym}", v.lower, v.upper),
        ));
    } else if v.enabled && v.lower == v.upper {
        errs.push(OlleyError::validation(
            at("upper"),
            "an enabled variable needs lower < upper (disable it to hold it fixed)",
        ));
    }
    match def.sign {
        Sign::Positive if v.lower <= 0.0 => {
            errs.push(OlleyError::validation(at("lower"), format!("{} must stay positive", v.id)))
        }
        Sign::Negative if v.upper >= 0.0 => {
            errs.push(OlleyError::validation(at("upper"), format!("{} must stay negative", v.id)))
        }
        _ => {}
    }
    let actual = def.unit.to_user(def.accessor.get(vehicle));
    let tol = 1e-9 * actual.abs().max(1.0);
    if let Some(r) = v.reference {
        if (r - actual).abs() > tol {
            errs.push(OlleyError::validation(
                at("reference"),
                format!("{r} {sym} differs from the vehicle's value {actual} {sym}"),
            ));
            return;
        }
    }
    if actual < v.lower - tol || actual > v.upper + tol {
        errs.push(OlleyError::validation(
            at("reference"),
            format!("the vehicle's value {actual} {sym} is outside [{}, {}]", v.lower, v.upper),
        ));
    }
}

fn objectives(file: &StudyFile, errs: &mut Vec<OlleyError>) -> Vec<ResolvedObjective> {
    if file.objectives.len() < 2 {
        errs.push(OlleyError::validation("objectives", "a multi-objective study needs at least 2 objectives"));
    }
    let mut out = Vec::new();
    for (i, o) in file.objectives.iter().enumerate() {
        let path = format!("objectives[{i}].metric");
        if let Err(m) = metric_available(&o.metric, file.mode) {
            errs.push(OlleyError::validation(path, m));
        } else if file.objectives[..i].iter().any(|p| p.metric == o.metric) {
            errs.push(OlleyError::validation(path, format!("'{}' is listed twice", o.metric)));
        } else {
            out.push(ResolvedObjective { metric: o.metric.clone(), absolute: o.absolute });
        }
    }
    out
}

fn constraints(file: &StudyFile, errs: &mut Vec<OlleyError>) -> Vec<ResolvedConstraint> {
    let mut out = Vec::new();
    for (i, c) in file.constraints.iter().enumerate() {
        let at = |field: &str| format!("constraints[{i}].{field}");
        let n0 = errs.len();
        if let Err(m) = metric_available(&c.metric, file.mode) {
            errs.push(OlleyError::validation(at("metric"), m));
        } else if file.constraints[..i].iter().any(|p| p.metric == c.metric) {
            errs.push(OlleyError::validation(at("metric"), format!("'{}' is constrained twice", c.metric)));
        }
        let lower = c.lower.unwrap_or(f64::NEG_INFINITY);
        let upper = c.upper.unwrap_or(f64::INFINITY);
        for (name, x) in [("lower", c.lower), ("upper", c.upper)] {
            if x.is_some_and(|x| !x.is_finite()) {
                errs.push(OlleyError::validation(at(name), "must be a finite number or absent"));
            }
        }
        if lower > upper {
            errs.push(OlleyError::validation(
                at("lower"),
                format!("lower bound {lower} is above the upper bound {upper}"),
            ));
        }
        if !(TARGET_RANGE.0..=TARGET_RANGE.1).contains(&c.target.abs()) {
            errs.push(OlleyError::validation(
                at("target"),
                format!(
                    "{} must be non-zero with a magnitude in [{:e}, {:e}] (the penalty divides by it)",
                    c.target, TARGET_RANGE.0, TARGET_RANGE.1
                ),
            ));
        }
        if errs.len() == n0 {
            let group = metric_group(&c.metric).unwrap_or(MetricGroup::Handling);
            out.push(ResolvedConstraint { metric: c.metric.clone(), lower, upper, target: c.target, group });
        }
    }
    out
}

/// Accepted magnitudes of a constraint target: the penalty squares violation/target, so a
/// target of 10⁻³²⁰ (subnormal) makes it infinite.
pub const TARGET_RANGE: (f64, f64) = (1e-9, 1e9);
/// Largest penalty weight: with targets in [`TARGET_RANGE`] the penalty stays finite.
pub const MAX_PENALTY_WEIGHT: f64 = 1e6;

fn penalty_and_algorithm(file: &StudyFile, errs: &mut Vec<OlleyError>) {
    let p = &file.penalty;
    for (name, w) in [("penalty.handling", p.handling), ("penalty.ride", p.ride)] {
        if !(w.is_finite() && (0.0..=MAX_PENALTY_WEIGHT).contains(&w)) {
            errs.push(OlleyError::validation(name, format!("weight {w} must be in [0, {MAX_PENALTY_WEIGHT:e}]")));
        }
    }
    let a = &file.algorithm;
    if a.population < 4 || a.population > 10_000 {
        errs.push(OlleyError::validation("algorithm.population", format!("{} is outside [4, 10000]", a.population)));
    }
    if a.optimizer == Optimizer::RmMeda && a.clusters < 1 {
        errs.push(OlleyError::validation("algorithm.clusters", "RM-MEDA needs at least one cluster"));
    } else if a.optimizer == Optimizer::RmMeda && a.population < a.clusters.saturating_mul(2) {
        errs.push(OlleyError::validation(
            "algorithm.population",
            format!("population {} is below 2·K = {}", a.population, a.clusters.saturating_mul(2)),
        ));
    }
    if a.doe_size < a.population || a.doe_size > 1_000_000 {
        errs.push(OlleyError::validation("algorithm.doe_size", format!("{} must be between the population ({}) and 1000000: the initial population is preselected from the DOE", a.doe_size, a.population)));
    }
    if a.generations > 100_000 {
        errs.push(OlleyError::validation("algorithm.generations", format!("{} is above 100000", a.generations)));
    }
    // Both constraint handlings and both modes are valid; nothing more to check for them.
    let _ = (ConstraintHandling::Penalty, StudyMode::Linear);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::file::StudyFile;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn paths(f: &StudyFile) -> Vec<String> {
        match validate(f) {
            Ok(_) => vec![],
            Err(e) => e
                .into_iter()
                .map(|e| match e {
                    OlleyError::Validation { path, .. } => path,
                    other => panic!("{other:?}"),
                })
                .collect(),
        }
    }

    #[test]
    fn default_and_quick_studies_are_valid() {
        let s = validate(&StudyFile::default_study()).unwrap_or_else(|e| panic!("{e:?}"));
        assert_eq!(s.variables.len(), 97, "enabled variables of the default study (docs/study.md)");
        assert_eq!(s.objectives.len(), 8);
        assert_eq!(s.constraints.len(), 6);
        assert_eq!(s.constraints.iter().filter(|c| c.group == MetricGroup::Ride).count(), 3);
        for v in &s.variables {
            assert!(v.lower <= v.reference && v.reference <= v.upper, "{}", v.def.id);
        }
        assert!(validate(&StudyFile::quick_study()).is_ok());
    }

    #[test]
    fn a_cluster_count_past_half_the_address_space_is_an_error_not_an_overflow() {
        let mut f = StudyFile::default_study();
        f.algorithm.clusters = usize::MAX;
        assert_eq!(paths(&f), vec!["algorithm.population".to_string()]);
    }

    #[test]
    fn every_problem_is_reported_at_its_field() {
        let mut f = StudyFile::default_study();
        f.variables[17].lower = f.variables[17].upper + 1.0;
        f.variables[3].reference = Some(1e6);
        f.variables[5].lower += 15.0; // moves the bound past the reference
        f.variables[8].id = "front.hardpoints.nowhere.x".into();
        f.variables[9].id = f.variables[10].id.clone();
        f.objectives[2].metric = "comfort_index".into();
        f.constraints[1].target = 0.0;
        f.constraints[4].lower = Some(0.9);
        f.algorithm.population = 8;
        f.penalty.ride = -1.0;
        let p = paths(&f);
        for want in [
            "variables[17].lower",
            "variables[17].reference",
            "variables[3].reference",
            "variables[9].reference",
            "variables[5].reference",
            "variables[8].id",
            "variables[10].id",
            "objectives[2].metric",
            "constraints[1].target",
            "constraints[4].lower",
            "algorithm.population",
            "penalty.ride",
        ] {
            assert!(p.iter().any(|q| q == want), "{want} missing from {p:?}");
        }
        assert_eq!(p.len(), 12, "{p:?}");
    }

    #[test]
    fn sign_rules_keep_rates_positive_and_knees_on_their_side() {
        let mut f = StudyFile::default_study();
        let k = f.variables.iter().position(|v| v.id == "front.spring.rate").unwrap();
        f.variables[k].lower = 0.0;
        let j = f.variables.iter().position(|v| v.id == "rear.damper.v1").unwrap();
        f.variables[j].upper = 0.01;
        let p = paths(&f);
        assert_eq!(p, vec![format!("variables[{k}].lower"), format!("variables[{j}].upper")]);
    }

    #[test]
    fn metric_availability_depends_on_mode() {
        let mut f = StudyFile::default_study();
        f.objectives.push(crate::study::file::Objective { metric: "dlc_peak_roll_deg".into(), absolute: false });
        f.objectives.push(crate::study::file::Objective { metric: "yaw_phase_0p35hz_deg".into(), absolute: true });
        assert_eq!(paths(&f), vec!["objectives[8].metric".to_string()]);
        f.mode = StudyMode::Time;
        assert!(paths(&f).is_empty());
    }

    #[test]
    fn validate_one_counts_the_rest() {
        let mut f = StudyFile::default_study();
        f.variables[0].lower = 1e9;
        f.variables[1].lower = 1e9;
        let e = validate_one(&f).err().expect("invalid").to_string();
        assert!(e.starts_with("variables[0].lower") && e.contains("and 3 more problems"), "{e}");
    }
}
