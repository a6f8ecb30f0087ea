//! The ride and handling metric catalog (stable ids, units, definitions) and the evaluation of
//! a vehicle's metrics in the linear and time modes.

pub(crate) mod catalog;
#[cfg(test)]
mod catalog_doc;
pub mod evaluate;
pub mod linear_metrics;
pub mod names;
pub(crate) mod resolve;
pub(crate) mod ride_rates;
pub mod time_metrics;
pub mod time_steps;

pub use catalog::{find, MetricGroup, MetricInfo, CATALOG};
pub use evaluate::{evaluate, speed_from_kmh, EvalOptions, Evaluation, Mode, RoadSpec, TrackCoherence};
pub use resolve::{resolve, ResolvedMetric};
