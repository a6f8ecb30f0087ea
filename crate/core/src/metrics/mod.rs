//! The ride and handling metric catalog: stable ids, units and definitions.

pub mod catalog;

pub use catalog::{find, MetricGroup, MetricInfo, CATALOG};
