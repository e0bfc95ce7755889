//! The 1976 standard atmosphere (to 20 km) and the CS-25.341 design gust velocity.

use crate::units::{FT, SLUG_PER_FT3, Units};

/// Density [slug/ft^3 | kg/m^3] at geometric altitude [ft | m], 0..20 km; None outside.
/// Troposphere: rho = rho0 (T/T0)^(g/(R a) - 1), T = T0 - a h; above 11 km isothermal.
pub fn density(altitude: f64, units: Units) -> Option<f64> {
    let h_m = altitude * units.metres_per_length();
    if !(-0.5..=20_000.0).contains(&h_m) {
        return None;
    }
    const T0: f64 = 288.15;
    const LAPSE: f64 = 0.0065;
    const RHO0: f64 = 1.225;
    const G: f64 = 9.80665;
    const R: f64 = 287.052_87;
    let exponent = G / (R * LAPSE) - 1.0;
    let rho_si = if h_m <= 11_000.0 {
        RHO0 * ((T0 - LAPSE * h_m) / T0).powf(exponent)
    } else {
        let t11 = T0 - LAPSE * 11_000.0;
        let rho11 = RHO0 * (t11 / T0).powf(exponent);
        rho11 * (-(G / (R * t11)) * (h_m - 11_000.0)).exp()
    };
    Some(match units {
        Units::Us => rho_si / SLUG_PER_FT3,
        Units::Si => rho_si,
    })
}

/// Speed of sound [ft/s | m/s] at geometric altitude [ft | m], 0..20 km; None outside:
/// a = sqrt(gamma R T) with the temperature of [`density`]'s atmosphere (T0 - a h to 11 km,
/// isothermal above), gamma = 1.4.
pub fn speed_of_sound(altitude: f64, units: Units) -> Option<f64> {
    let h_m = altitude * units.metres_per_length();
    if !(-0.5..=20_000.0).contains(&h_m) {
        return None;
    }
    let t = 288.15 - 0.0065 * h_m.min(11_000.0);
    Some((1.4 * 287.052_87 * t).sqrt() / units.metres_per_length())
}

/// CS-25.341(a) design gust velocity, true airspeed [ft/s | m/s]:
/// U_ds = U_ref F_g (H / 350 ft)^(1/6), U_ref (EAS) 56 ft/s at sea level to 44 ft/s at
/// 15,000 ft, then to 20.86 ft/s at 60,000 ft (linear), converted to TAS with sqrt(rho0/rho).
/// None if H is outside 30..350 ft.
pub fn cs25_design_gust(
    altitude: f64,
    gradient: f64,
    fg: f64,
    rho: f64,
    units: Units,
) -> Option<f64> {
    let gradient_ft = gradient * units.metres_per_length() / FT;
    if !(30.0 - 1e-9..=350.0 + 1e-9).contains(&gradient_ft) {
        return None;
    }
    design_gust_formula(altitude, gradient, fg, rho, units)
}

/// The same formula at any H > 0 (`gust-loads` past the CS range, with a warning).
pub fn design_gust_formula(
    altitude: f64,
    gradient: f64,
    fg: f64,
    rho: f64,
    units: Units,
) -> Option<f64> {
    let to_ft = units.metres_per_length() / FT;
    let h_ft = altitude * to_ft;
    let gradient_ft = gradient * to_ft;
    if gradient_ft.is_nan() || gradient_ft <= 0.0 {
        return None;
    }
    let u_ref_eas_fps = if h_ft <= 15_000.0 {
        56.0 - (56.0 - 44.0) * h_ft.max(0.0) / 15_000.0
    } else {
        44.0 - (44.0 - 20.86) * (h_ft.min(60_000.0) - 15_000.0) / 45_000.0
    };
    let rho0 = density(0.0, units)?;
    let u_tas_fps = u_ref_eas_fps * (rho0 / rho).sqrt();
    Some(u_tas_fps * fg * (gradient_ft / 350.0).powf(1.0 / 6.0) / to_ft)
}

/// CS-25.341(b)(3) limit turbulence intensity at V_C, true airspeed [ft/s | m/s]:
/// U_sigma = U_sigma,ref F_g, U_sigma,ref 90 ft/s (27.43 m/s) at sea level, linear to 79 ft/s
/// (24.08 m/s) at 24,000 ft (7315 m), then constant to 60,000 ft (above: held, the rule ends).
/// At V_D it is half this, linear in between (the caller's speed factor). The design load is
/// P = P_1g +- U_sigma A-bar (CS-25.341(b)(1)).
pub fn cs25_turbulence_intensity(altitude: f64, fg: f64, units: Units) -> f64 {
    let to_ft = units.metres_per_length() / FT;
    let h_ft = (altitude * to_ft).max(0.0);
    let u_ref_fps = if h_ft <= 24_000.0 {
        90.0 - (90.0 - 79.0) * h_ft / 24_000.0
    } else {
        79.0
    };
    u_ref_fps * fg / to_ft
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 1976 standard atmosphere's tabulated speed of sound: 340.294 m/s (1116.45 ft/s) at
    /// sea level, 295.070 m/s from 11 to 20 km.
    #[test]
    fn val_speed_of_sound_is_the_standard_atmospheres() {
        let a0 = speed_of_sound(0.0, Units::Si).unwrap();
        assert!((a0 - 340.294).abs() < 2e-3, "{a0}");
        assert!((speed_of_sound(0.0, Units::Us).unwrap() - 1116.45).abs() < 1e-2);
        let a11 = speed_of_sound(15_000.0, Units::Si).unwrap();
        assert!((a11 - 295.070).abs() < 2e-3, "{a11}");
        assert!(speed_of_sound(30_000.0, Units::Si).is_none());
    }

    #[test]
    fn val_cs25_turbulence_intensity_table() {
        // CS-25.341(b)(3): 90 ft/s TAS at sea level, 79 ft/s at 24,000 ft and above; SI 27.43
        // and 24.08 m/s (rounded in the rule).
        let us = |h: f64| cs25_turbulence_intensity(h, 1.0, Units::Us);
        assert!((us(0.0) - 90.0).abs() < 1e-12);
        assert!((us(12_000.0) - 84.5).abs() < 1e-12);
        assert!((us(24_000.0) - 79.0).abs() < 1e-12 && (us(40_000.0) - 79.0).abs() < 1e-12);
        assert!((cs25_turbulence_intensity(0.0, 1.0, Units::Si) - 27.43).abs() < 5e-3);
        assert!((cs25_turbulence_intensity(7315.0, 1.0, Units::Si) - 24.08).abs() < 5e-3);
        assert!((cs25_turbulence_intensity(0.0, 0.8, Units::Us) - 72.0).abs() < 1e-12);
    }

    #[test]
    fn val_sea_level_density_matches_paper() {
        // The paper's rho = 0.0023769 slug/ft^3.
        let rho = density(0.0, Units::Us).unwrap();
        assert!((rho - 0.0023769).abs() < 5e-8, "{rho}");
        assert!((density(0.0, Units::Si).unwrap() - 1.225).abs() < 1e-12);
        // 1976 standard atmosphere, 10 km: 0.41351 kg/m^3; 15 km: 0.19476 kg/m^3 (geopotential
        // tables; geometric-vs-geopotential difference is below 0.5 % here).
        assert!((density(10_000.0, Units::Si).unwrap() / 0.41351 - 1.0).abs() < 6e-3);
        assert!((density(15_000.0, Units::Si).unwrap() / 0.19476 - 1.0).abs() < 6e-3);
        assert!(density(30_000.0, Units::Si).is_none());
    }

    #[test]
    fn val_cs25_gust_sea_level_350ft_is_56fps() {
        let u =
            cs25_design_gust(0.0, 350.0, 1.0, density(0.0, Units::Us).unwrap(), Units::Us).unwrap();
        assert!((u - 56.0).abs() < 1e-9);
        let u30 =
            cs25_design_gust(0.0, 30.0, 0.5, density(0.0, Units::Us).unwrap(), Units::Us).unwrap();
        assert!((u30 - 28.0 * (30.0f64 / 350.0).powf(1.0 / 6.0)).abs() < 1e-9);
        assert!(cs25_design_gust(0.0, 400.0, 1.0, 0.0023769, Units::Us).is_none());
    }
}
