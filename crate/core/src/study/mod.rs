//! The suspension study: versioned study file, variable catalog, validation, the DOE + RM-MEDA
//! workflow, results and the Table-3-style report.
