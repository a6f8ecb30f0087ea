//! The suspension study: versioned study file, variable catalog, validation, the DOE + RM-MEDA
//! workflow, results and the Table-3-style report.

pub mod file;
pub mod metric_ids;
pub mod units;
pub mod validate;
pub mod variables;

pub use file::StudyFile;
pub use validate::{validate, validate_one, Study};
