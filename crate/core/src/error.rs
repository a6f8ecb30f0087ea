//! The typed errors of olley-core. Every failure a user can cause names its cause; nothing here
//! panics on bad input and no result carries a NaN in place of an error.

use std::fmt;

/// Result alias used across olley-core.
pub type Result<T, E = OlleyError> = std::result::Result<T, E>;

/// Why something could not be computed.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum OlleyError {
    /// Input that breaks a rule of its schema; `path` names the field, e.g. `variables[17].lower`.
    Validation { path: String, message: String },
    /// Malformed text input (JSON, `.tir`, CSV, share link).
    Parse { what: String, message: String },
    /// A hardpoint set that cannot be assembled at a given wheel travel (m) and rack travel (m).
    Assembly { constraint: String, travel: f64, rack: f64, message: String },
    /// A simulation or iteration that left its stable range.
    Diverged { what: String, at: f64, message: String },
    /// A physically invalid design (wheel lift, bottoming beyond a limit, no equilibrium …).
    InvalidDesign { reason: String },
    /// A request that makes no sense (negative length, unknown id, …).
    InvalidArgument { message: String },
    /// The caller asked to stop.
    Cancelled,
}

impl OlleyError {
    pub fn validation(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Validation { path: path.into(), message: message.into() }
    }
    pub fn parse(what: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Parse { what: what.into(), message: message.into() }
    }
    pub fn invalid_argument(message: impl Into<String>) -> Self {
        Self::InvalidArgument { message: message.into() }
    }
    pub fn invalid_design(reason: impl Into<String>) -> Self {
        Self::InvalidDesign { reason: reason.into() }
    }
}

impl fmt::Display for OlleyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Validation { path, message } => write!(f, "{path}: {message}"),
            Self::Parse { what, message } => write!(f, "cannot parse {what}: {message}"),
            Self::Assembly { constraint, travel, rack, message } => write!(
                f,
                "suspension cannot be assembled ({constraint}) at wheel travel {:.1} mm, rack {:.1} mm: {message}",
                travel * 1e3,
                rack * 1e3
            ),
            Self::Diverged { what, at, message } => write!(f, "{what} diverged at {at}: {message}"),
            Self::InvalidDesign { reason } => write!(f, "invalid design: {reason}"),
            Self::InvalidArgument { message } => write!(f, "{message}"),
            Self::Cancelled => write!(f, "cancelled"),
        }
    }
}

impl std::error::Error for OlleyError {}
