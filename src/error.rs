//! Error values of the library: scenario input errors and numerical trouble.

use std::path::{Path, PathBuf};

use thiserror::Error;

/// Bad input in a scenario file or in an override of one of its values (`section.key=value`,
/// the CLI's `--set`). Every variant names the file and the key; the binary maps these to exit
/// code 2.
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
    /// An override (`spec` = `section.key=value`) that cannot apply, or whose value the key
    /// refuses.
    #[error("{}: the override `{spec}`: expected {expected}", file.display())]
    Override {
        file: PathBuf,
        spec: String,
        expected: String,
    },
}

/// Numerical trouble: never a panic, never NaN in an output.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum NumericError {
    #[error("mass matrix is not positive definite at V = {}: {detail}", short_number(*speed))]
    MassNotPositiveDefinite { speed: f64, detail: String },
    #[error("integration failed at t = {} s: {detail}", short_number(*t_s))]
    Integration { t_s: f64, detail: String },
    #[error("non-finite value in {what} at t = {} s", short_number(*t_s))]
    NonFinite { what: String, t_s: f64 },
    #[error("eigenvalue computation failed at V = {}: {detail}", short_number(*speed))]
    Eigen { speed: f64, detail: String },
    #[error("{0}")]
    Other(String),
    /// An analysis stopped because its caller raised its [`crate::cancel::Cancel`] flag; it
    /// becomes [`Error::Cancelled`] as an [`Error`].
    #[error("cancelled")]
    Cancelled,
}

/// Any library error.
#[derive(Debug, Error)]
pub enum Error {
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    #[error(transparent)]
    Numeric(NumericError),
    #[error("{context}: {source}")]
    Io {
        context: String,
        source: std::io::Error,
    },
    #[error("{0}")]
    Output(String),
    /// A sweep point whose scenario is invalid (exit code 2): `at` names the point's values.
    #[error("sweep point {at}: {source}")]
    AtSweepPoint { at: String, source: ScenarioError },
    /// What a parameter asks for is not in the result (exit code 2), e.g. `mode` = `pitch` at a
    /// speed without a pitch root; `what` says what is missing.
    #[error("{what}")]
    NotFound {
        parameter: &'static str,
        what: String,
    },
    /// An analysis of the free response after the gusts, asked of a scenario whose gust
    /// `gust[index]` never ends (exit code 2).
    #[error(
        "validate identifies the free response after the gusts, but gust[{index}] has no end: give it a `duration`"
    )]
    EndlessGust { index: usize },
    /// A computation stopped because its caller raised its [`crate::cancel::Cancel`] flag
    /// (e.g. Ctrl-C in Python); what it had computed is dropped.
    #[error("cancelled")]
    Cancelled,
    /// A parameter value the function cannot take (exit code 2), e.g. `shard` = `3/2`.
    /// `parameter` is the library's name (an options field or argument); see [`Error::named`].
    #[error("{}", self.named(&str::to_string))]
    InvalidParameter {
        parameter: &'static str,
        expected: String,
        found: String,
    },
    /// A parameter asking for what the model lacks (exit code 2), e.g. `animate` on a model
    /// file without `[geometry]`; `reason` says what is missing.
    #[error("{}", self.named(&str::to_string))]
    Unsupported {
        parameter: &'static str,
        reason: String,
    },
    /// A scan over ratios of the reference speed of a model file that has none (exit code 2).
    #[error("{}", self.named(&str::to_string))]
    NoReferenceSpeed { parameter: &'static str },
    /// A sweep axis (`axis`, `axis2`) that cannot be swept (exit code 2): its `from` or `to` is
    /// not finite, or it has no `steps`.
    #[error("{}", self.named(&str::to_string))]
    InvalidAxis {
        parameter: &'static str,
        from: f64,
        to: f64,
        steps: usize,
    },
    /// Both axes of a sweep on the same scenario key (exit code 2).
    #[error("{}", self.named(&str::to_string))]
    SameAxisKey { key: String },
    /// A column (the `time` column or one of the `columns`) a CSV file does not have (exit
    /// code 2). `column` and the file's `columns` are held clipped to 60 characters each.
    #[error("{}", self.named(&str::to_string))]
    NoSuchColumn {
        file: PathBuf,
        parameter: &'static str,
        column: String,
        columns: Vec<String>,
    },
    /// A data file (a CSV record) whose content cannot be used (exit code 2): `what` says where
    /// (row, column) and what was expected.
    #[error("{}: {what}", file.display())]
    BadData { file: PathBuf, what: String },
    /// An output path flexfly will not write (exit code 2): `why` is what it is or lacks.
    #[error("{}: {why}", path.display())]
    OutputPath { path: PathBuf, why: String },
    /// `merge` given no shard files (exit code 2).
    #[error("merge: expected at least one shard file")]
    NoShards,
    /// `merge` given some shards of a batch but not these, as `K/N` (exit code 2).
    #[error("merge: missing shard(s) {}", missing.join(", "))]
    MissingShards { missing: Vec<String> },
    /// A JSON document that is not the sweep `merge` expects; `what` names the key (exit
    /// code 2).
    #[error("merge: expected a sweep JSON document: {what}")]
    NotASweep { what: String },
    /// A figure path whose extension names no format the plots write (.png, .svg; exit code 2).
    #[error("{}", self.named(&str::to_string))]
    FigureFormat { path: PathBuf },
    /// An analysis that assumes a response that settles (`what`), asked of an aircraft that is
    /// unstable at the scenario's flight condition (exit code 2): `kind` is `flutter` or
    /// `divergence`, `root` the growing root (re, |im|) [1/s], `speed` in `speed_unit`.
    #[error(
        "{}: [flight]: {what} needs a stable aircraft, but at V = {speed:.2} {speed_unit} it is unstable ({kind}: the root s = {:.4} {:+.4}i 1/s grows)",
        file.display(),
        root.0,
        root.1
    )]
    Unstable {
        file: PathBuf,
        what: String,
        speed: f64,
        speed_unit: &'static str,
        kind: &'static str,
        root: (f64, f64),
    },
}

/// A cancelled analysis is [`Error::Cancelled`], whatever raised it.
impl From<NumericError> for Error {
    fn from(e: NumericError) -> Self {
        match e {
            NumericError::Cancelled => Error::Cancelled,
            e => Error::Numeric(e),
        }
    }
}

impl Error {
    /// Whether the input is at fault (exit code 2: a bad scenario, parameter or file) rather
    /// than the computation or the system (exit code 1). Every variant is listed, so a new one
    /// must be classified.
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::Scenario(_)
            | Error::AtSweepPoint { .. }
            | Error::NotFound { .. }
            | Error::EndlessGust { .. }
            | Error::InvalidParameter { .. }
            | Error::Unsupported { .. }
            | Error::NoReferenceSpeed { .. }
            | Error::InvalidAxis { .. }
            | Error::SameAxisKey { .. }
            | Error::NoSuchColumn { .. }
            | Error::BadData { .. }
            | Error::OutputPath { .. }
            | Error::NoShards
            | Error::MissingShards { .. }
            | Error::NotASweep { .. }
            | Error::FigureFormat { .. }
            | Error::Unstable { .. } => true,
            Error::Numeric(_) | Error::Io { .. } | Error::Output(_) | Error::Cancelled => false,
        }
    }

    /// The message with each request parameter it names shown as `name(parameter)`: how a
    /// front end puts its own spelling on the library's names (the command line: its flags).
    /// The Display of every error is `named(&str::to_string)`, the library's names.
    pub fn named(&self, name: &dyn Fn(&str) -> String) -> String {
        match self {
            Error::InvalidParameter {
                parameter,
                expected,
                found,
            } => format!("{}: expected {expected}, found {found}", name(parameter)),
            Error::Unsupported { parameter, reason } => format!("{}: {reason}", name(parameter)),
            Error::NoReferenceSpeed { parameter } => format!(
                "{} scans ratios of the reference speed; the model file has no reference_speed",
                name(parameter)
            ),
            Error::InvalidAxis {
                parameter,
                from,
                to,
                steps,
            } => {
                // The second axis's bounds are `from2`, `to2`, `steps2`.
                let tag = if *parameter == "axis2" { "2" } else { "" };
                format!(
                    "{}: expected finite {}/{} and {} >= 1, found {from} .. {to}, {steps}",
                    name(parameter),
                    name(&format!("from{tag}")),
                    name(&format!("to{tag}")),
                    name(&format!("steps{tag}"))
                )
            }
            Error::SameAxisKey { key } => format!(
                "{}: expected a key other than {}, found `{key}` twice",
                name("axis2"),
                name("axis")
            ),
            Error::NoSuchColumn {
                file,
                parameter,
                column,
                columns,
            } => format!(
                "{}: {}: no column `{column}`; columns: {}",
                file.display(),
                name(parameter),
                columns.join(", ")
            ),
            Error::FigureFormat { path } => format!(
                "{} {}: expected a file name ending in .png or .svg",
                name("figure"),
                path.display()
            ),
            other => other.to_string(),
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// At most 200 characters of user input in a message (a 100 kB key stays readable).
/// A number as typed for moderate magnitudes, in exponent form (`1e308`) otherwise: messages
/// stay short (1e80 would print 81 digits). Here, not in `io` where the other number formats
/// are, because `io` uses this module's errors and these messages need it; `io` re-exports it.
pub fn short_number(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e6 || v.abs() < 1e-3) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The range [lo, hi] in words: the smallest positive double is "positive", the largest
/// finite one no bound.
pub fn range_text(lo: f64, hi: f64) -> String {
    let open_top = hi == f64::MAX;
    match (lo == f64::MIN_POSITIVE, lo == 0.0, open_top) {
        (true, _, true) => "a positive number".into(),
        (true, _, false) => format!("a positive number up to {}", short_number(hi)),
        (_, true, true) => "a number >= 0".into(),
        (_, _, true) => format!("a number >= {}", short_number(lo)),
        _ => format!("a number from {} to {}", short_number(lo), short_number(hi)),
    }
}

/// `x` in [lo, hi] and finite, or [`Error::InvalidParameter`] naming `parameter`.
pub fn check_range(parameter: &'static str, x: f64, lo: f64, hi: f64) -> Result<()> {
    if x.is_finite() && x >= lo && x <= hi {
        return Ok(());
    }
    Err(Error::InvalidParameter {
        parameter,
        expected: range_text(lo, hi),
        found: short_number(x),
    })
}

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

/// serde's name of an expected type in the words of a scenario's author ("f64" is "a number").
fn expected_in_words(ex: &str) -> String {
    match ex.trim() {
        "f64" | "f32" | "a float" => "a number".into(),
        "i64" | "i32" | "u64" | "u32" | "u16" | "u8" | "usize" | "an integer" => {
            "a whole number".into()
        }
        "a boolean" | "bool" => "true or false".into(),
        "a string" | "a borrowed string" | "string" => "text in quotes, e.g. \"dryden\"".into(),
        "a sequence" => "a list in brackets, e.g. [1.0, 2.0]".into(),
        "a map" | "struct" => "a table of keys".into(),
        other if other.starts_with("struct ") => "a table of keys".into(),
        other => other.to_string(),
    }
}

/// serde's description of the value it found, in words: `string "abc"` is `the text "abc"`.
fn found_in_words(found: &str) -> String {
    let f = found.trim();
    let (kind, rest) = f.split_once(' ').unwrap_or((f, ""));
    let value = rest.trim().trim_matches('`');
    match kind {
        "string" if value.is_empty() => "text".into(),
        "string" => format!("the text {value}"),
        "integer" => format!("the whole number {value}"),
        "floating" => format!(
            "the number {}",
            value.trim_start_matches("point").trim().trim_matches('`')
        ),
        "boolean" => value.to_string(),
        "sequence" => "a list".into(),
        "map" => "a table".into(),
        _ => f.to_string(),
    }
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
            found_in_words(f.trim_start_matches("invalid type: ")),
            expected_in_words(ex),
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
