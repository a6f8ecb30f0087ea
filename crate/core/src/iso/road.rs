//! ISO 8608:2016 road roughness: classes, the displacement PSD and its temporal and velocity
//! forms, band variance, and the two-track input spectra a frequency-domain ride model needs.
//!
//! All PSDs are one-sided. Spatial frequency n in cycles/m, temporal frequency f in Hz,
//! speed v in m/s:
//! * G_d(n) = G_d(n0)·(n/n0)^(−w), n0 = 0.1 cycles/m (ISO 8608 eq. 2), unit m³;
//! * angular form G_d(Ω) = G_d(n)/(2π), Ω = 2πn rad/m;
//! * temporal G(f) = G_d(f/v)/v (m²/Hz); velocity PSD G_ż(f) = (2πf)²·G(f) (m²/s²/Hz),
//!   which for w = 2 is the constant (2π·n0)²·G_d(n0)·v.

use super::coherence::Coherence;
use crate::{math, OlleyError, Result};
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;
use std::str::FromStr;

/// The reference spatial frequency of ISO 8608, cycles/m.
pub const N0: f64 = 0.1;
/// The band commonly used for vehicle ride, cycles/m (ISO 8608 Annex; 0.011–2.83).
pub const DEFAULT_BAND: (f64, f64) = (0.011, 2.83);

/// ISO 8608 road classes; each is represented by the geometric mean of its G_d(n0) limits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
pub enum RoadClass {
    A,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
}

impl RoadClass {
    pub const ALL: [RoadClass; 8] = [Self::A, Self::B, Self::C, Self::D, Self::E, Self::F, Self::G, Self::H];

    /// Geometric-mean G_d(n0) in m³: 16e-6·4^k for class index k (A = 0); the class limits
    /// are half and twice this value (ISO 8608 Table 1).
    pub fn gd_n0(self) -> f64 {
        16e-6 * math::powi(4.0, self as i32)
    }

    /// (lower, upper) limits of G_d(n0), m³.
    pub fn limits(self) -> (f64, f64) {
        (0.5 * self.gd_n0(), 2.0 * self.gd_n0())
    }

    /// Class letter.
    pub fn letter(self) -> char {
        (b'A' + self as u8) as char
    }
}

impl FromStr for RoadClass {
    type Err = OlleyError;
    fn from_str(s: &str) -> Result<Self> {
        let t = s.trim().to_ascii_uppercase();
        Self::ALL
            .into_iter()
            .find(|c| t.len() == 1 && t.starts_with(c.letter()))
            .ok_or_else(|| OlleyError::invalid_argument(format!("unknown road class '{}' (expected A to H)", s.trim())))
    }
}

/// A road displacement spectrum G_d(n) = G_d(n0)·(n/n0)^(−w).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RoadSpectrum {
    /// G_d(n0), m³.
    pub gd_n0: f64,
    /// Waviness w (2 for the ISO classes).
    pub waviness: f64,
}

impl RoadSpectrum {
    /// The spectrum of an ISO class (geometric mean, w = 2).
    pub fn class(class: RoadClass) -> Self {
        Self { gd_n0: class.gd_n0(), waviness: 2.0 }
    }

    /// A custom spectrum; G_d(n0) > 0 and 0 < w ≤ 5 (ISO 8608 measured roads lie in 1.5–3.5).
    pub fn custom(gd_n0: f64, waviness: f64) -> Result<Self> {
        if !(gd_n0.is_finite() && gd_n0 > 0.0) {
            return Err(OlleyError::validation("road.gd_n0", format!("G_d(n0) must be positive, got {gd_n0}")));
        }
        if !(waviness.is_finite() && waviness > 0.0 && waviness <= 5.0) {
            return Err(OlleyError::validation("road.waviness", format!("waviness must be in (0, 5], got {waviness}")));
        }
        Ok(Self { gd_n0, waviness })
    }

    /// G_d(n), m³ (n in cycles/m, n > 0; 0 for n ≤ 0).
    pub fn displacement_psd(&self, n: f64) -> f64 {
        if n <= 0.0 {
            return 0.0;
        }
        self.gd_n0 * math::pow(n / N0, -self.waviness)
    }

    /// G_d(Ω) = G_d(n)/(2π) for angular spatial frequency Ω = 2πn (rad/m), m³/rad.
    pub fn displacement_psd_angular(&self, omega: f64) -> f64 {
        self.displacement_psd(omega / (2.0 * PI)) / (2.0 * PI)
    }

    /// Temporal displacement PSD at speed v: G(f) = G_d(f/v)/v, m²/Hz.
    pub fn temporal_psd(&self, f_hz: f64, speed: f64) -> f64 {
        self.displacement_psd(f_hz / speed) / speed
    }

    /// Temporal PSD of the profile's vertical velocity: (2πf)²·G(f), (m/s)²/Hz.
    pub fn velocity_psd(&self, f_hz: f64, speed: f64) -> f64 {
        let w = 2.0 * PI * f_hz;
        w * w * self.temporal_psd(f_hz, speed)
    }

    /// σ² = ∫ G_d(n) dn over [n1, n2], m² (closed form; for w = 2:
    /// G_d(n0)·n0²·(1/n1 − 1/n2)).
    pub fn band_variance(&self, n1: f64, n2: f64) -> f64 {
        let w = self.waviness;
        let c = self.gd_n0 * math::pow(N0, w);
        if (w - 1.0).abs() < 1e-12 {
            c * math::ln(n2 / n1)
        } else {
            c * (math::pow(n1, 1.0 - w) - math::pow(n2, 1.0 - w)) / (w - 1.0)
        }
    }
}

/// Two parallel wheel tracks: one spectrum, a left/right coherence model and a track width.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoTrack {
    pub spectrum: RoadSpectrum,
    pub coherence: Coherence,
    /// Track width B, m.
    pub track_width: f64,
}

impl TwoTrack {
    /// Left/right coherency γ at spatial frequency n (real, 0…1); see [`Coherence`].
    pub fn coherency(&self, n: f64) -> f64 {
        self.coherence.gamma(2.0 * PI * n, self.track_width, self.spectrum.waviness)
    }

    /// Spatial cross-spectrum G_LR(n) = γ(n)·G_d(n), m³ (real: the model has no phase).
    pub fn cross_psd(&self, n: f64) -> f64 {
        self.coherency(n) * self.spectrum.displacement_psd(n)
    }

    /// The 4×4 temporal cross-spectral matrix S(f) of the wheel inputs, ordered
    /// [front-left, front-right, rear-left, rear-right], m²/Hz (one-sided).
    ///
    /// Convention: u(f) are the complex amplitudes of the inputs, S = E[u·uᴴ], so that an
    /// output y = H·u has PSD H·S·Hᴴ. The rear wheels see the front track delayed by
    /// τ = wheelbase/speed: u_rear = e^(−j2πfτ)·u_front, hence S_front,rear = G·e^(+j2πfτ).
    pub fn wheel_input_csd(&self, f_hz: f64, speed: f64, wheelbase: f64) -> [[Complex64; 4]; 4] {
        let g = self.spectrum.temporal_psd(f_hz, speed);
        let gamma = self.coherency(f_hz / speed);
        let block = [[g, gamma * g], [gamma * g, g]];
        let tau = front_rear_delay(wheelbase, speed);
        let (s, c) = math::sin_cos(2.0 * PI * f_hz * tau);
        // delay[i]: phase factor of input i relative to the front axle.
        let delay = [Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0), Complex64::new(c, -s), Complex64::new(c, -s)];
        let mut m = [[Complex64::new(0.0, 0.0); 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] = delay[i] * delay[j].conj() * block[i % 2][j % 2];
            }
        }
        m
    }
}

/// Time by which a rear wheel follows the front wheel on the same track, s.
pub fn front_rear_delay(wheelbase: f64, speed: f64) -> f64 {
    wheelbase / speed
}

#[cfg(test)]
#[path = "road_tests.rs"]
mod tests;
