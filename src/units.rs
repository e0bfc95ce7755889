//! Unit systems: the paper's US customary (ft, slug, s) or SI (m, kg, s).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Units {
    /// ft, slug, s
    Us,
    /// m, kg, s
    Si,
}

impl Units {
    /// Length unit suffix for channel names.
    pub fn length(&self) -> &'static str {
        match self {
            Units::Us => "ft",
            Units::Si => "m",
        }
    }
    pub fn speed(&self) -> &'static str {
        match self {
            Units::Us => "ft/s",
            Units::Si => "m/s",
        }
    }
    /// Density unit text.
    pub fn density(&self) -> &'static str {
        match self {
            Units::Us => "slug/ft^3",
            Units::Si => "kg/m^3",
        }
    }
    /// Speed suffix usable in a column name.
    pub fn speed_tag(&self) -> &'static str {
        match self {
            Units::Us => "ft_s",
            Units::Si => "m_s",
        }
    }
    /// Standard gravity [ft/s^2 | m/s^2].
    pub fn g0(&self) -> f64 {
        match self {
            Units::Us => 9.80665 / FT,
            Units::Si => 9.80665,
        }
    }
    /// Metres per unit length.
    pub fn metres_per_length(&self) -> f64 {
        match self {
            Units::Us => FT,
            Units::Si => 1.0,
        }
    }
}

/// One foot in metres (exact).
pub const FT: f64 = 0.3048;
/// One slug/ft^3 in kg/m^3.
pub const SLUG_PER_FT3: f64 = 14.593_902_937_206_364 / (FT * FT * FT);
