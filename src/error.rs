//! Error values of the library: scenario input errors and numerical trouble.

use std::path::{Path, PathBuf};

use thiserror::Error;

/// Bad input in a scenario file or a `--set` override. Every variant names the file and the
/// key; the binary maps these to exit code 2.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ScenarioError {
    #[error("{}: cannot read: {message}", file.display())]
    Io { file: PathBuf, message: String },
    #[error("{}: not valid TOML: {message}", file.display())]
    Syntax { file: PathBuf, message: String },
    #[error("{}: missing key `{key}`", file.display())]
    Missing { file: PathBuf, key: String },
    #[error("{}: unknown key `{}`; expected {expected}", file.display(), quote(key))]
    Unknown {
        file: PathBuf,
        key: String,
        expected: String,
    },
    #[error("{}: `{key}`: expected {expected}, found {found}", file.display())]
    Invalid {
        file: PathBuf,
        key: String,
        expected: String,
        found: String,
    },
    #[error("{}: --set {spec}: expected {expected}", file.display())]
    Override {
        file: PathBuf,
        spec: String,
        expected: String,
    },
}

/// Numerical trouble: never a panic, never NaN in an output.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum NumericError {
    #[error("mass matrix is not positive definite at V = {speed}: {detail}")]
    MassNotPositiveDefinite { speed: f64, detail: String },
    #[error("integration failed at t = {t_s} s: {detail}")]
    Integration { t_s: f64, detail: String },
    #[error("non-finite value in {what} at t = {t_s} s")]
    NonFinite { what: String, t_s: f64 },
    #[error("eigenvalue computation failed at V = {speed}: {detail}")]
    Eigen { speed: f64, detail: String },
    #[error("{0}")]
    Other(String),
}

/// Any library error.
#[derive(Debug, Error)]
pub enum Error {
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    #[error(transparent)]
    Numeric(#[from] NumericError),
    #[error("{context}: {source}")]
    Io {
        context: String,
        source: std::io::Error,
    },
    #[error("{0}")]
    Output(String),
    /// A request that does not make sense for the scenario or options (exit code 2).
    #[error("{0}")]
    Usage(String),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// At most 200 characters of user input in a message (a 100 kB key stays readable).
fn quote(s: &str) -> String {
    match s.char_indices().nth(200) {
        Some((i, _)) => format!("{}...", &s[..i]),
        None => s.to_string(),
    }
}

/// At most ~200 characters of an offending input, so a message stays readable.
pub fn clip(s: &str) -> String {
    const MAX: usize = 200;
    if s.chars().count() <= MAX {
        return s.to_string();
    }
    let head: String = s.chars().take(MAX).collect();
    format!("{head}... ({} characters in all)", s.chars().count())
}

pub(crate) fn serde_error(
    file: &Path,
    e: serde_path_to_error::Error<toml::de::Error>,
) -> ScenarioError {
    let path = e.path().to_string();
    let inner = e.into_inner();
    let msg = inner.message().to_string();
    let join = |k: &str| {
        if path == "." || path.is_empty() {
            k.to_string()
        } else {
            format!("{path}.{k}")
        }
    };
    if let Some(rest) = msg.strip_prefix("missing field `") {
        let field = rest.split('`').next().unwrap_or("");
        return ScenarioError::Missing {
            file: file.to_path_buf(),
            key: join(field),
        };
    }
    if let Some(rest) = msg.strip_prefix("unknown field `") {
        let field = rest.split('`').next().unwrap_or("");
        let expected = msg
            .split_once(", expected ")
            .map(|(_, e)| e.to_string())
            .unwrap_or_default();
        let key = path.clone();
        let key = if key.ends_with(field) {
            key
        } else {
            join(field)
        };
        return ScenarioError::Unknown {
            file: file.to_path_buf(),
            key,
            expected,
        };
    }
    // Type errors: "invalid type: string \"x\", expected f64"
    let (found, expected) = match msg.split_once(", expected ") {
        Some((f, ex)) => (
            f.trim_start_matches("invalid type: ").to_string(),
            ex.to_string(),
        ),
        None => (String::new(), msg.clone()),
    };
    ScenarioError::Invalid {
        file: file.to_path_buf(),
        key: path,
        expected,
        found,
    }
}
