//! The ride and handling metric catalog: stable ids, units and definitions.

pub mod catalog;

pub mod resolve;

pub use catalog::{find, MetricGroup, MetricInfo, CATALOG};
pub use resolve::{resolve, ResolvedMetric};
