//! The International Standard Atmosphere (ISO 2533): troposphere with a lapse rate of
//! 6.5 K/km up to 11 km, isothermal above (valid to 20 km, far above any figure we fly).

/// Sea-level temperature, K.
pub const T0: f64 = 288.15;
/// Sea-level pressure, Pa.
pub const P0: f64 = 101_325.0;
/// Specific gas constant of dry air, J/(kg·K).
pub const R_AIR: f64 = 287.052_87;
/// Standard gravity, m/s².
pub const G0: f64 = 9.806_65;
/// Troposphere lapse rate, K/m.
pub const LAPSE: f64 = 0.0065;
/// Tropopause altitude, m.
pub const TROPOPAUSE: f64 = 11_000.0;

/// Air state at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Air {
    /// K
    pub temperature: f64,
    /// Pa
    pub pressure: f64,
    /// kg/m³
    pub density: f64,
    /// m/s
    pub speed_of_sound: f64,
}

/// ISA at geopotential altitude `altitude_m` (clamped to −500 m … 20 km).
pub fn isa(altitude_m: f64) -> Air {
    let h = altitude_m.clamp(-500.0, 20_000.0);
    let exponent = G0 / (R_AIR * LAPSE);
    let (temperature, pressure) = if h <= TROPOPAUSE {
        let t = T0 - LAPSE * h;
        (t, P0 * (t / T0).powf(exponent))
    } else {
        let t11 = T0 - LAPSE * TROPOPAUSE;
        let p11 = P0 * (t11 / T0).powf(exponent);
        (t11, p11 * (-G0 * (h - TROPOPAUSE) / (R_AIR * t11)).exp())
    };
    Air {
        temperature,
        pressure,
        density: pressure / (R_AIR * temperature),
        speed_of_sound: (1.4 * R_AIR * temperature).sqrt(),
    }
}

/// ISA density alone, kg/m³: ρ0·(T/T0)^(g/(R·L) − 1) in the troposphere. The same values as
/// [`isa`], without its pressure and speed of sound: the force model asks for it four times a
/// step.
#[inline]
pub fn isa_density(altitude_m: f64) -> f64 {
    let h = altitude_m.clamp(-500.0, 20_000.0);
    if h <= TROPOPAUSE {
        let rho0 = P0 / (R_AIR * T0);
        rho0 * ((T0 - LAPSE * h) / T0).powf(G0 / (R_AIR * LAPSE) - 1.0)
    } else {
        isa(h).density
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values of the ISO 2533 / US 1976 tables by geopotential altitude.
    #[test]
    fn matches_the_standard_tables() {
        let sea = isa(0.0);
        assert!((sea.density - 1.225).abs() < 1e-3);
        assert!((sea.speed_of_sound - 340.294).abs() < 1e-2);
        let h5 = isa(5000.0);
        assert!((h5.temperature - 255.65).abs() < 1e-9);
        assert!((h5.pressure - 54_020.0).abs() < 20.0);
        assert!((h5.density - 0.7361).abs() < 1e-3);
        let h15 = isa(15_000.0);
        assert!((h15.temperature - 216.65).abs() < 1e-9);
        assert!((h15.pressure - 12_044.6).abs() < 1.0);
        assert!((h15.density - 0.193_67).abs() < 1e-4);
        for h in [-500.0, 0.0, 1500.0, 10_999.0, 11_000.0, 15_000.0] {
            assert!((isa_density(h) - isa(h).density).abs() < 1e-12 * isa(h).density);
        }
    }
}
