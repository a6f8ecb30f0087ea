//! The metrics of the `time` evaluation mode (see [`super::evaluate`]).

use super::evaluate::EvalOptions;
use crate::vehicle::Vehicle;
use crate::{OlleyError, Result};
use std::collections::BTreeMap;

/// Every time-mode metric of `veh`.
pub fn time_metrics(_veh: &mut Vehicle, _opts: &EvalOptions) -> Result<BTreeMap<String, f64>> {
    Err(OlleyError::invalid_argument("time mode is not available yet"))
}
