//! Pacejka Magic Formula tyre, coefficients from a `.tir` property file:
//! - MF 5.2 / PAC2002 (`FITTYP` 5, 6, 21): Pacejka, *Tyre and Vehicle Dynamics*, 2nd ed. 2006,
//!   section 4.3.2; MF-Tyre 5.2 and ADAMS PAC2002 documentation;
//! - MF 6.1 and 6.2 (`FITTYP` 61, 62): Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. 2012
//!   (with I. Besselink), section 4.3.2 eqs. 4.E1–4.E78 and appendix 3, and Besselink, Schmeitz
//!   & Pacejka, "An improved Magic Formula/Swift tyre model that can handle inflation pressure
//!   changes", *Vehicle System Dynamics* 48 (2010) S1, appendix — with inflation pressure, the
//!   α* = tan α and cos'α corrections, camber stiffness PKY6/PKY7 and the MF 6.x load shifts.
//!
//! Overturning (Mx) and rolling-resistance (My) moments for both: `moments.rs`.
//!
//! # Axes and signs (ISO 8855 / TYDEX W-axes of the tyre, the convention of MF-Tyre files)
//! x forward along the wheel heading in the road plane, y left, z up; forces act on the tyre from
//! the road.
//! - κ = −(Vx − Ω·Re)/|Vx|: positive when driving (wheel spins faster than it rolls) → Fx > 0.
//! - α = atan(Vsy/|Vx|), Vsy the lateral (y) velocity of the contact point in tyre axes: positive
//!   when the wheel moves to its left, i.e. the wheel points to the RIGHT of its path → Fy < 0
//!   (PKY1 < 0). A wheel steered left of its path has α < 0 and Fy > 0.
//! - γ: inclination of the wheel plane, positive for a positive rotation about x — top of the wheel
//!   tilted to the right (−y). Camber thrust pushes towards the tilt, so γ > 0 → Fy < 0. On a car,
//!   a LEFT wheel has γ = −camber and a RIGHT wheel γ = +camber (camber < 0 = top inboard).
//! - Mz about +z (up): positive α gives positive Mz (the aligning moment turns the wheel towards
//!   its path).
//!
//! TYRESIDE: a file measured on one side and mounted on the other is mirrored (see
//! [`MagicFormula::on_side`]). Turn slip is not modelled (ζ0…ζ8 = 1, as MF-Tyre with turn slip off).
//!
//! Forces always include combined slip (USE_MODE 4). `vx` only enters as cos α (= Vcx/Vc); the
//! slip definitions and any low-speed treatment are the caller's. Inputs are clamped to the file's
//! valid ranges (KPUMIN/KPUMAX, ALPMIN/ALPMAX, CAMMIN/CAMMAX, Fz ≤ FZMAX) as MF-Tyre does; NaN slip
//! is treated as zero slip and Fz ≤ 0 (or NaN) gives zero forces, so outputs are always finite.

mod aligning;
mod coefficients;
mod combined;
mod keys;
mod mf6;
mod moments;
mod pure;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_mf6;
#[cfg(test)]
mod tests_shipped;

pub use coefficients::MfCoefficients;

use super::tir::{TirFile, TirValue};
use super::{TyreForceModel, TyreForces, TyreInput, WheelSide};
use crate::math::{cos, sin, tan};
use crate::{OlleyError, Result};

/// Which Magic Formula a file is fitted for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitType {
    /// MF 5.2 / PAC2002 (`FITTYP` 5, 6 or 21).
    Mf52,
    /// MF 6.1 (`FITTYP` 61).
    Mf61,
    /// MF 6.2 (`FITTYP` 62).
    Mf62,
}

impl FitType {
    pub fn is_mf6(self) -> bool {
        self != FitType::Mf52
    }
    /// The `FITTYP` value.
    pub fn fittyp(self) -> u32 {
        match self {
            FitType::Mf52 => 52,
            FitType::Mf61 => 61,
            FitType::Mf62 => 62,
        }
    }
}

/// A Magic Formula tyre ready to evaluate: all lookups and unit conversions done at construction.
#[derive(Clone, Debug, PartialEq)]
pub struct MagicFormula {
    c: MfCoefficients,
    fit: FitType,
    /// FNOMIN (N), unscaled.
    fnomin: f64,
    /// NOMPRES (Pa), the pressure the coefficients refer to; `None` switches the pressure terms off.
    nominal_pressure: Option<f64>,
    /// Pressure used (Pa): INFLPRES unless set by [`MagicFormula::with_pressure`].
    pressure: Option<f64>,
    /// dpi = (p − NOMPRES)/NOMPRES.
    dpi: f64,
    /// LONGVL (m/s), the reference speed of My.
    v0: f64,
    /// TYRESIDE of the file; `None` for symmetric or unknown.
    file_side: Option<WheelSide>,
    /// True when the tyre is mounted on the side opposite to TYRESIDE.
    mirror: bool,
    /// LATERAL_STIFFNESS (N/m) and PCFY3 of an MF 6.x file, for the relaxation length.
    lateral_stiffness: Option<(f64, f64)>,
    warnings: Vec<String>,
    /// Scaled nominal load Fz0' = FNOMIN·λFz0 (N).
    fz0: f64,
    /// Unloaded radius R0 (m).
    r0: f64,
    fz_max: f64,
    /// Smallest load at which the relaxation length is evaluated (N, > 0).
    fz_relax_min: f64,
    kappa_range: (f64, f64),
    alpha_range: (f64, f64),
    gamma_range: (f64, f64),
    vertical_stiffness: Option<f64>,
}

/// Slip state after clamping, with the normalised load change dfz = (Fz − Fz0')/Fz0'.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Slip {
    pub fz: f64,
    pub dfz: f64,
    pub kappa: f64,
    pub alpha: f64,
    pub gamma: f64,
    /// α* = tan α (MF 6.x; = α for MF 5.2).
    pub alpha_star: f64,
    /// γ* = sin γ (MF 6.x; = γ for MF 5.2).
    pub gamma_star: f64,
    /// cos'α = Vcx/Vc = cos α for steady forward rolling (MF 6.x only).
    pub cos_alpha: f64,
    /// Forward speed (m/s), for My.
    pub vx: f64,
}

fn tir_err(message: impl Into<String>) -> OlleyError {
    OlleyError::parse("tyre property file (.tir)", message)
}

/// SI factor of a unit name in the `[UNITS]` section.
fn unit_factor(tir: &TirFile, key: &str, units: &[(&[&str], f64)]) -> Result<f64> {
    let entry = tir.entry_in("UNITS", key).or_else(|| tir.entry(key));
    let Some(TirValue::Text(name)) = entry.map(|e| &e.value) else { return Ok(1.0) };
    let lower = name.trim().to_ascii_lowercase();
    units
        .iter()
        .find(|(names, _)| names.contains(&lower.as_str()))
        .map(|(_, f)| *f)
        .ok_or_else(|| tir_err(format!("[UNITS] {key} = '{name}' is not supported")))
}

/// The fit type from FITTYP, else from PROPERTY_FILE_FORMAT; unsupported values are errors.
fn check_model(tir: &TirFile, warnings: &mut Vec<String>) -> Result<FitType> {
    let from_format = match tir.text("PROPERTY_FILE_FORMAT") {
        None => None,
        Some(fmt) => match fmt.to_ascii_uppercase().as_str() {
            "PAC2002" | "MF_05" | "MF_52" | "MF52" => Some(FitType::Mf52),
            "MF61" | "MF_61" => Some(FitType::Mf61),
            "MF62" | "MF_62" => Some(FitType::Mf62),
            "MF-TYRE" | "MF_TYRE" | "MFTYRE" | "USER" => None,
            _ => {
                return Err(tir_err(format!(
                    "{} is not supported (Olley reads Magic Formula files: PAC2002, MF-TYRE, MF61, MF62)",
                    describe(tir, "PROPERTY_FILE_FORMAT")
                )))
            }
        },
    };
    let fit = match tir.number("FITTYP")? {
        Some(f) if [5.0, 6.0, 21.0, 52.0].contains(&f) => FitType::Mf52,
        Some(f) if [61.0].contains(&f) => FitType::Mf61,
        Some(f) if [62.0].contains(&f) => FitType::Mf62,
        Some(_) => {
            return Err(tir_err(format!(
                "{} is not supported (Olley reads MF 5.2 / PAC2002: 5, 6, 21, 52; MF 6.1: 61; MF 6.2: 62)",
                describe(tir, "FITTYP")
            )))
        }
        None => match from_format {
            Some(f) => f,
            None => {
                warnings.push(
                    "neither FITTYP nor PROPERTY_FILE_FORMAT names the fit type: read as MF 5.2 / PAC2002".into(),
                );
                FitType::Mf52
            }
        },
    };
    Ok(fit)
}

fn describe(tir: &TirFile, key: &str) -> String {
    match tir.entry(key) {
        Some(e) => format!(
            "line {}: {key} = {}",
            e.line,
            match &e.value {
                TirValue::Number(v) => format!("{v}"),
                TirValue::Text(t) => t.clone(),
            }
        ),
        None => format!("{key} (missing)"),
    }
}

fn require(tir: &TirFile, key: &str, ok: bool, rule: &str) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(tir_err(format!("{} {rule}", describe(tir, key))))
    }
}

fn range(tir: &TirFile, lo: &str, hi: &str, default: (f64, f64), scale: f64) -> Result<(f64, f64)> {
    let r = (tir.number_or(lo, default.0)? * scale, tir.number_or(hi, default.1)? * scale);
    require(tir, hi, r.0 < r.1, &format!("must exceed {lo}"))?;
    Ok(r)
}

impl MagicFormula {
    /// Parses `.tir` text and builds the tyre.
    pub fn from_tir_text(text: &str) -> Result<Self> {
        Self::from_tir(&TirFile::parse(text)?)
    }

    /// Builds the tyre from a parsed `.tir` file: checks the model type and units, converts the
    /// dimensional keys to SI and validates the coefficients every evaluation divides by.
    pub fn from_tir(tir: &TirFile) -> Result<Self> {
        let mut warnings = tir.warnings.clone();
        let fit = check_model(tir, &mut warnings)?;
        let length = unit_factor(
            tir,
            "LENGTH",
            &[
                (&["meter", "metre", "m", "meters", "metres"], 1.0),
                (&["millimeter", "millimetre", "mm"], 1e-3),
                (&["centimeter", "centimetre", "cm"], 1e-2),
                (&["inch", "in"], 0.0254),
                (&["foot", "ft"], 0.3048),
            ],
        )?;
        let force = unit_factor(
            tir,
            "FORCE",
            &[
                (&["newton", "n"], 1.0),
                (&["kilonewton", "kn"], 1e3),
                (&["pound_force", "lbf"], 4.448_221_615_260_5),
                (&["kg_force", "kgf"], 9.806_65),
            ],
        )?;
        unit_factor(tir, "ANGLE", &[(&["radian", "radians", "rad"], 1.0)])
            .map_err(|_| tir_err("[UNITS] ANGLE must be 'radian': MF coefficients per degree are not supported"))?;
        unit_factor(
            tir,
            "MASS",
            &[
                (&["kg", "kilogram", "kilograms"], 1.0),
                (&["gram", "g"], 1e-3),
                (&["tonne", "t"], 1e3),
                (&["pound_mass", "lbm"], 0.453_592_37),
            ],
        )?;
        let time = unit_factor(
            tir,
            "TIME",
            &[
                (&["second", "seconds", "sec", "s"], 1.0),
                (&["millisecond", "ms"], 1e-3),
                (&["minute", "min"], 60.0),
                (&["hour", "h"], 3600.0),
            ],
        )?;
        let c = MfCoefficients::read(tir)?;
        let fnomin = tir.number_or("FNOMIN", 0.0)? * force;
        let r0 = tir.number_or("UNLOADED_RADIUS", 0.0)? * length;
        require(tir, "FNOMIN", fnomin > 0.0, "must be > 0 N")?;
        require(tir, "UNLOADED_RADIUS", r0 > 0.0, "must be > 0")?;
        for (key, v) in [
            ("LFZO", c.lfzo),
            ("LMUX", c.lmux),
            ("LMUY", c.lmuy),
            ("PCX1", c.pcx1),
            ("PDX1", c.pdx1),
            ("PKX1", c.pkx1),
            ("PCY1", c.pcy1),
            ("PDY1", c.pdy1),
            ("PKY2", c.pky2),
        ] {
            require(tir, key, v > 0.0, "must be > 0")?;
        }
        require(tir, "PKY1", c.pky1 < 0.0, "must be < 0 (ISO/TYDEX axes: positive slip angle gives negative Fy)")?;
        require(tir, "PTY1", c.pty1 >= 0.0, "must be ≥ 0")?;
        require(tir, "PTY2", c.pty1 == 0.0 || c.pty2 > 0.0, "must be > 0 when PTY1 is given")?;
        let fz0 = fnomin * c.lfzo;
        let fz_min = tir.number_or("FZMIN", 0.0)? * force;
        let fz_max = tir.number_or("FZMAX", 3.0 * fnomin / force)? * force;
        require(tir, "FZMAX", fz_max > fz_min.max(0.0), "must exceed FZMIN and 0")?;
        // The nominal load normalises dfz = (Fz − Fz0')/Fz0'. Fitting tools may leave FNOMIN a
        // little above the measured load range (a published FSAE fit has FNOMIN = 1.35·FZMAX):
        // loads are then clamped to FZMAX, which the warning says. A scaled nominal load more
        // than twice FZMAX (e.g. FNOMIN = 300000 with FZMAX = 10000, or LFZO = 60) is a broken file.
        require(
            tir,
            "FZMAX",
            fz0 <= 2.0 * fz_max,
            &format!("must be at least half the scaled nominal load FNOMIN·LFZO = {fz0} N ({})", describe(tir, "LFZO")),
        )?;
        if fz0 > fz_max {
            warnings.push(format!(
                "{} is below the scaled nominal load FNOMIN·LFZO = {fz0} N: loads above FZMAX are clamped to it",
                describe(tir, "FZMAX")
            ));
        }
        let half_pi = std::f64::consts::FRAC_PI_2;
        let stiffness = tir.number("VERTICAL_STIFFNESS")?.map(|k| k * force / length);
        let pa = force / (length * length);
        let nominal_pressure = match tir.number("NOMPRES")? {
            Some(p) if p > 0.0 => Some(p * pa),
            Some(_) => return Err(tir_err(format!("{} must be > 0", describe(tir, "NOMPRES")))),
            None => None,
        };
        let pressure = match tir.number("INFLPRES")? {
            Some(p) if p > 0.0 => Some(p * pa),
            Some(_) => return Err(tir_err(format!("{} must be > 0", describe(tir, "INFLPRES")))),
            None => nominal_pressure,
        };
        if fit.is_mf6() && nominal_pressure.is_none() {
            warnings.push("NOMPRES is missing: the inflation-pressure terms (PPX*, PPY*, PPZ*, PPMX1) are off".into());
        }
        let v0 = tir.number_or("LONGVL", 16.7)? * length / time;
        require(tir, "LONGVL", v0 > 0.0, "must be > 0")?;
        let file_side = match tir.text("TYRESIDE").map(|t| t.trim().to_ascii_uppercase()) {
            Some(t) if t == "LEFT" => Some(WheelSide::Left),
            Some(t) if t == "RIGHT" => Some(WheelSide::Right),
            Some(t) if t == "SYMMETRIC" || t == "UNKNOWN" || t.is_empty() => None,
            Some(_) => {
                warnings.push(format!("{} is not LEFT, RIGHT or SYMMETRIC: never mirrored", describe(tir, "TYRESIDE")));
                None
            }
            None => None,
        };
        let lateral_stiffness = match tir.number("LATERAL_STIFFNESS")? {
            Some(k) if fit.is_mf6() && k > 0.0 => Some((k * force / length, tir.number_or("PCFY3", 0.0)?)),
            _ => None,
        };
        keys::report(tir, fit, &mut warnings);
        let mut tyre = Self {
            fit,
            fnomin,
            nominal_pressure,
            pressure,
            dpi: 0.0,
            v0,
            file_side,
            mirror: false,
            lateral_stiffness,
            warnings,
            fz0,
            r0,
            fz_max,
            fz_relax_min: fz_min.max(0.05 * fz0).min(fz_max),
            kappa_range: range(tir, "KPUMIN", "KPUMAX", (-1.5, 1.5), 1.0)?,
            alpha_range: range(tir, "ALPMIN", "ALPMAX", (-half_pi, half_pi), 1.0)?,
            gamma_range: range(tir, "CAMMIN", "CAMMAX", (-0.261_8, 0.261_8), 1.0)?,
            vertical_stiffness: stiffness,
            c,
        };
        tyre.dpi = tyre.pressure_increment();
        Ok(tyre)
    }

    fn pressure_increment(&self) -> f64 {
        match (self.pressure, self.nominal_pressure) {
            (Some(p), Some(p0)) if self.fit.is_mf6() => (p - p0) / p0,
            _ => 0.0,
        }
    }

    /// The same tyre at inflation pressure `p` (Pa, finite, > 0) instead of the file's INFLPRES.
    /// Only MF 6.x files have pressure terms; for an MF 5.2 file, or one without NOMPRES, the
    /// forces do not change.
    pub fn with_pressure(mut self, p: f64) -> Result<Self> {
        if !(p.is_finite() && p > 0.0 && p < 1e8) {
            return Err(OlleyError::validation("tyre.pressure", format!("must be in (0, 1e8) Pa, got {p}")));
        }
        self.pressure = Some(p);
        self.dpi = self.pressure_increment();
        Ok(self)
    }

    /// The same tyre mounted on `side`: mirrored (α, γ → −α, −γ; Fy, Mz, Mx → −Fy, −Mz, −Mx) when
    /// the file's TYRESIDE is the other side, as MF-Tyre does. A file without TYRESIDE (or
    /// SYMMETRIC) is never mirrored.
    pub fn on_side(mut self, side: WheelSide) -> Self {
        self.mirror = self.file_side.is_some_and(|s| s != side);
        self
    }

    /// Fit type of the file.
    pub fn fit_type(&self) -> FitType {
        self.fit
    }

    /// Inflation pressure used (Pa), if the file or [`MagicFormula::with_pressure`] gives one.
    pub fn pressure(&self) -> Option<f64> {
        self.pressure
    }

    /// What the reader and the model were lenient about: repeated keys or sections, coefficients
    /// that took their default, unknown keys. One line each.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    pub fn coefficients(&self) -> &MfCoefficients {
        &self.c
    }
    /// Scaled nominal load Fz0' = FNOMIN·λFz0 (N).
    pub fn nominal_load(&self) -> f64 {
        self.fz0
    }
    /// Unloaded radius R0 of the property file (m).
    pub fn unloaded_radius(&self) -> f64 {
        self.r0
    }
    /// VERTICAL_STIFFNESS of the file (N/m), if given. The vehicle file's own value is what the
    /// vehicle model uses; this is for cross-checks.
    pub fn vertical_stiffness(&self) -> Option<f64> {
        self.vertical_stiffness
    }

    /// Clamps an input to the valid ranges; `None` when the tyre carries no load.
    pub(crate) fn slip(&self, fz: f64, kappa: f64, alpha: f64, gamma: f64) -> Option<Slip> {
        if fz.is_nan() || fz <= 0.0 {
            return None;
        }
        let clean = |x: f64, (lo, hi): (f64, f64)| if x.is_nan() { 0.0 } else { x.clamp(lo, hi) };
        let fz = fz.min(self.fz_max);
        let (kappa, alpha, gamma) =
            (clean(kappa, self.kappa_range), clean(alpha, self.alpha_range), clean(gamma, self.gamma_range));
        let (alpha_star, gamma_star, cos_alpha) = if self.fit.is_mf6() {
            // tan α stays finite: |α| ≤ π/2 − 1e-3 for the tangent.
            (tan(alpha.clamp(-1.5697, 1.5697)), sin(gamma), cos(alpha))
        } else {
            (alpha, gamma, f64::NAN) // MF 5.2 evaluates its own cos α where it needs it
        };
        Some(Slip {
            fz,
            dfz: (fz - self.fz0) / self.fz0,
            kappa,
            alpha,
            gamma,
            alpha_star,
            gamma_star,
            cos_alpha,
            vx: 0.0,
        })
    }

    /// Pure-slip lateral force Fy0 (N) at load `fz`, slip angle `alpha`, inclination `gamma`.
    pub fn pure_lateral(&self, fz: f64, alpha: f64, gamma: f64) -> f64 {
        self.slip(fz, 0.0, alpha, gamma).map_or(0.0, |s| {
            if self.fit.is_mf6() {
                self.lateral6(&s, s.gamma_star).fy
            } else {
                self.lateral_pure(&s, s.gamma).fy
            }
        })
    }

    /// Pure-slip longitudinal force Fx0 (N).
    pub fn pure_longitudinal(&self, fz: f64, kappa: f64, gamma: f64) -> f64 {
        self.slip(fz, kappa, 0.0, gamma).map_or(0.0, |s| {
            if self.fit.is_mf6() {
                self.longitudinal6(&s).fx
            } else {
                self.longitudinal_pure(&s).fx
            }
        })
    }

    /// Cornering stiffness K_y = ∂Fy/∂α at α = 0 (N/rad, NEGATIVE in these axes) at inclination γ:
    /// MF 5.2 K_y = PKY1·Fz0'·sin(2·atan(Fz/(PKY2·Fz0')))·(1 − PKY3·|γ|)·λKy; MF 6.x eq. 4.E25
    /// (see `mf6`).
    pub fn lateral_slip_stiffness(&self, fz: f64, gamma: f64) -> f64 {
        self.slip(fz, 0.0, 0.0, gamma).map_or(0.0, |s| {
            if self.fit.is_mf6() {
                self.ky6(&s, s.gamma_star)
            } else {
                self.ky(&s, s.gamma * self.c.lgay)
            }
        })
    }
}

impl TyreForceModel for MagicFormula {
    fn forces(&self, input: &TyreInput) -> TyreForces {
        let m = if self.mirror { -1.0 } else { 1.0 };
        match self.slip(input.fz, input.kappa, m * input.alpha, m * input.gamma) {
            Some(mut s) => {
                s.vx = if input.vx.is_finite() { input.vx } else { 0.0 };
                let f = if self.fit.is_mf6() { self.combined6(&s) } else { self.combined(&s) };
                let (mx, my) = self.moments(&s, f.fx, f.fy);
                TyreForces { fx: f.fx, fy: m * f.fy, mz: m * f.mz, mx: m * mx, my }
            }
            None => TyreForces::default(),
        }
    }

    /// σα = PTY1·sin(2·atan(Fz/(PTY2·Fz0')))·R0·λFz0·λσα (PAC2002, at γ = 0). An MF 6.x file
    /// with LATERAL_STIFFNESS C_Fy gives σα = |K_yα|/(C_Fy·(1 + PCFY3·dpi)) (Pacejka 2012 sec. 7.2,
    /// the carcass-compliance relaxation length). Without either, the estimate
    /// σα = 1.5·R0·K_y(Fz)/K_y(Fz0') (about 1.5 R0 at nominal load, typical of passenger tyres,
    /// with the load dependence of the cornering stiffness). Fz is held in
    /// [min(max(FZMIN, 0.05·Fz0'), FZMAX), FZMAX] first, so the length is always > 0 and a lag
    /// equation never divides by zero.
    fn relaxation_length(&self, fz: f64) -> f64 {
        let lo = self.fz_relax_min.min(self.fz_max);
        let fz = if fz.is_nan() { lo } else { fz.max(lo).min(self.fz_max) };
        let c = &self.c;
        let sigma = if c.pty1 > 0.0 {
            c.pty1 * pure::sin_2atan(fz / (c.pty2 * self.fz0)) * self.r0 * c.lfzo * c.lsgal
        } else if let Some((k, pcfy3)) = self.lateral_stiffness {
            self.lateral_slip_stiffness(fz, 0.0).abs() / (k * (1.0 + pcfy3 * self.dpi)).max(1.0) * c.lsgal
        } else {
            1.5 * self.r0 * self.lateral_slip_stiffness(fz, 0.0) / self.lateral_slip_stiffness(self.fz0, 0.0) * c.lsgal
        };
        if sigma.is_finite() && sigma > 1e-4 {
            sigma
        } else {
            1e-4
        }
    }

    /// The positive cornering stiffness C_α = −∂Fy/∂α at α = 0, γ = 0 (N/rad).
    fn cornering_stiffness(&self, fz: f64) -> f64 {
        -self.lateral_slip_stiffness(fz, 0.0)
    }
}
