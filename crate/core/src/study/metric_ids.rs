//! Which metric ids a study may use: the catalog's fixed ids plus the parametric phase ids
//! `yaw_phase_<f>hz_deg` and `lat_acc_phase_<f>hz_deg`, where `<f>` is a frequency in Hz with
//! `p` as the decimal point (`0p35` = 0.35 Hz), so that any frequency can be chosen.

use super::file::StudyMode;
use crate::metrics::{find, MetricGroup};

/// Parametric families: (prefix, suffix). Both are handling FRF phases.
const PARAMETRIC: [(&str, &str); 2] = [("yaw_phase_", "hz_deg"), ("lat_acc_phase_", "hz_deg")];

/// Highest frequency (Hz) a parametric phase may ask for: the handling FRFs cover 0–3 Hz
/// (the range of the paper's eq. 8); beyond that the ISO 7401 pulse has little energy.
pub const MAX_PHASE_FREQUENCY_HZ: f64 = 3.0;

/// The frequency (Hz) of a parametric phase id, if `id` is one.
pub fn parametric_frequency(id: &str) -> Option<f64> {
    PARAMETRIC.iter().find_map(|(pre, suf)| {
        let f = id.strip_prefix(pre)?.strip_suffix(suf)?;
        let ok = !f.is_empty() && f.chars().all(|c| c.is_ascii_digit() || c == 'p') && f.matches('p').count() <= 1;
        if !ok || f.starts_with('p') || f.ends_with('p') {
            return None;
        }
        f.replace('p', ".").parse::<f64>().ok()
    })
}

/// The eq. 19 group of a metric id (parametric ids are handling), `None` if unknown.
pub fn metric_group(id: &str) -> Option<MetricGroup> {
    match find(id) {
        Some(m) => Some(m.group),
        None => parametric_frequency(id).map(|_| MetricGroup::Handling),
    }
}

/// The catalog unit of a metric id.
pub fn metric_unit(id: &str) -> &'static str {
    find(id).map_or("deg", |m| m.unit)
}

/// Metrics only the time-domain simulation computes: the double lane change runs the nonlinear
/// model with its closed-loop driver.
fn time_only(id: &str) -> bool {
    id.starts_with("dlc_")
}

/// `Ok` when `id` exists and is computed in `mode`; otherwise the message to show.
pub fn metric_available(id: &str, mode: StudyMode) -> Result<(), String> {
    if find(id).is_none() {
        match parametric_frequency(id) {
            None => return Err(format!("unknown metric '{id}'")),
            Some(f) if !(f > 0.0 && f <= MAX_PHASE_FREQUENCY_HZ) => {
                return Err(format!("'{id}': frequency {f} Hz is outside (0, {MAX_PHASE_FREQUENCY_HZ}] Hz"))
            }
            Some(_) => {}
        }
    }
    if mode == StudyMode::Linear && time_only(id) {
        return Err(format!("'{id}' is only computed in time mode"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parametric_ids_parse_their_frequency() {
        assert_eq!(parametric_frequency("yaw_phase_0p35hz_deg"), Some(0.35));
        assert_eq!(parametric_frequency("lat_acc_phase_1hz_deg"), Some(1.0));
        for bad in ["yaw_phase_hz_deg", "yaw_phase_0p3p5hz_deg", "yaw_phase_p5hz_deg", "yaw_phase_1e2hz_deg", "roll_phase_1hz_deg"] {
            assert_eq!(parametric_frequency(bad), None, "{bad}");
        }
        assert!(metric_available("yaw_phase_4hz_deg", StudyMode::Linear).is_err());
        assert!(metric_available("yaw_phase_0hz_deg", StudyMode::Linear).is_err());
        assert_eq!(metric_group("yaw_phase_0p2hz_deg"), Some(MetricGroup::Handling));
        assert_eq!(metric_group("dynamic_index"), Some(MetricGroup::Ride));
        assert_eq!(metric_group("nonsense"), None);
    }
}
