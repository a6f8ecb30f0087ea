//! The MF 5.2 / PAC2002 coefficients Olley reads from a `.tir` file, with their defaults.
//!
//! Every coefficient is dimensionless or per radian (MF normalises forces by Fz, moments by Fz·R0).
//! Missing coefficients default to 0 and missing scaling factors (λ, the `L…` keys) to 1, as in
//! MF-Tyre. Names, meanings and equations: Pacejka, *Tyre and Vehicle Dynamics* (2nd ed. 2006,
//! 3rd ed. 2012), section 4.3.2, and the MF-Tyre 5.2 / ADAMS PAC2002 property-file documentation.

use super::super::tir::TirFile;
use crate::Result;

macro_rules! coefficients {
    ($( $field:ident $key:literal $default:literal $doc:literal )*) => {
        /// MF 5.2 / PAC2002 coefficients (see each field; `.tir` key in upper case).
        #[derive(Clone, Debug, PartialEq)]
        pub struct MfCoefficients { $( #[doc = $doc] pub $field: f64, )* }

        impl MfCoefficients {
            /// Every `.tir` key Olley reads, with its default and meaning (for docs and tools).
            pub const TABLE: &'static [(&'static str, f64, &'static str)] = &[$( ($key, $default, $doc) ),*];

            /// Reads every coefficient; absent keys take their default, non-numeric ones are errors.
            pub fn read(tir: &TirFile) -> Result<Self> {
                Ok(Self { $( $field: tir.number_or($key, $default)?, )* })
            }
        }
    };
}

coefficients! {
    // [SCALING_COEFFICIENTS] (λ)
    lfzo "LFZO" 1.0 "λFz0: scale factor of nominal (rated) load"
    lcx "LCX" 1.0 "λCx: scale factor of Fx shape factor"
    lmux "LMUX" 1.0 "λμx: scale factor of Fx peak friction coefficient"
    lex "LEX" 1.0 "λEx: scale factor of Fx curvature factor"
    lkx "LKX" 1.0 "λKx: scale factor of Fx slip stiffness"
    lhx "LHX" 1.0 "λHx: scale factor of Fx horizontal shift"
    lvx "LVX" 1.0 "λVx: scale factor of Fx vertical shift"
    lgax "LGAX" 1.0 "λγx: scale factor of camber for Fx"
    lcy "LCY" 1.0 "λCy: scale factor of Fy shape factor"
    lmuy "LMUY" 1.0 "λμy: scale factor of Fy peak friction coefficient"
    ley "LEY" 1.0 "λEy: scale factor of Fy curvature factor"
    lky "LKY" 1.0 "λKy: scale factor of Fy cornering stiffness"
    lhy "LHY" 1.0 "λHy: scale factor of Fy horizontal shift"
    lvy "LVY" 1.0 "λVy: scale factor of Fy vertical shift"
    lgay "LGAY" 1.0 "λγy: scale factor of camber for Fy"
    ltr "LTR" 1.0 "λt: scale factor of peak of pneumatic trail"
    lres "LRES" 1.0 "λMr: scale factor for offset of residual torque"
    lgaz "LGAZ" 1.0 "λγz: scale factor of camber for Mz"
    lxal "LXAL" 1.0 "λxα: scale factor of α influence on Fx (combined slip)"
    lyka "LYKA" 1.0 "λyκ: scale factor of κ influence on Fy (combined slip)"
    lvyka "LVYKA" 1.0 "λVyκ: scale factor of κ-induced Fy"
    ls "LS" 1.0 "λs: scale factor of moment arm of Fx"
    lsgkp "LSGKP" 1.0 "λσκ: scale factor of relaxation length of Fx"
    lsgal "LSGAL" 1.0 "λσα: scale factor of relaxation length of Fy"
    // [LONGITUDINAL_COEFFICIENTS]
    pcx1 "PCX1" 0.0 "Shape factor Cfx for longitudinal force"
    pdx1 "PDX1" 0.0 "Longitudinal friction μx at Fznom"
    pdx2 "PDX2" 0.0 "Variation of friction μx with load"
    pdx3 "PDX3" 0.0 "Variation of friction μx with camber squared"
    pex1 "PEX1" 0.0 "Longitudinal curvature Efx at Fznom"
    pex2 "PEX2" 0.0 "Variation of curvature Efx with load"
    pex3 "PEX3" 0.0 "Variation of curvature Efx with load squared"
    pex4 "PEX4" 0.0 "Factor in curvature Efx while driving (sign of κ)"
    pkx1 "PKX1" 0.0 "Longitudinal slip stiffness Kfx/Fz at Fznom"
    pkx2 "PKX2" 0.0 "Variation of slip stiffness Kfx/Fz with load"
    pkx3 "PKX3" 0.0 "Exponent in slip stiffness Kfx/Fz with load"
    phx1 "PHX1" 0.0 "Horizontal shift Shx at Fznom"
    phx2 "PHX2" 0.0 "Variation of shift Shx with load"
    pvx1 "PVX1" 0.0 "Vertical shift Svx/Fz at Fznom"
    pvx2 "PVX2" 0.0 "Variation of shift Svx/Fz with load"
    rbx1 "RBX1" 0.0 "Slope factor for combined-slip Fx reduction"
    rbx2 "RBX2" 0.0 "Variation of slope of Fx reduction with κ"
    rbx3 "RBX3" 0.0 "Influence of camber on stiffness of Fx reduction (MF 6.1; 0 in MF 5.2)"
    rcx1 "RCX1" 0.0 "Shape factor for combined-slip Fx reduction"
    rex1 "REX1" 0.0 "Curvature factor of combined Fx"
    rex2 "REX2" 0.0 "Curvature factor of combined Fx with load"
    rhx1 "RHX1" 0.0 "Shift factor for combined-slip Fx reduction"
    ptx1 "PTX1" 0.0 "Relaxation length σκ0/Fz at Fznom"
    ptx2 "PTX2" 0.0 "Variation of σκ0/Fz with load"
    ptx3 "PTX3" 0.0 "Variation of σκ0/Fz with exponent of load"
    // [LATERAL_COEFFICIENTS]
    pcy1 "PCY1" 0.0 "Shape factor Cfy for lateral force"
    pdy1 "PDY1" 0.0 "Lateral friction μy at Fznom"
    pdy2 "PDY2" 0.0 "Variation of friction μy with load"
    pdy3 "PDY3" 0.0 "Variation of friction μy with camber squared"
    pey1 "PEY1" 0.0 "Lateral curvature Efy at Fznom"
    pey2 "PEY2" 0.0 "Variation of curvature Efy with load"
    pey3 "PEY3" 0.0 "Zero-order camber dependency of curvature Efy (sign of α)"
    pey4 "PEY4" 0.0 "Variation of curvature Efy with camber"
    pky1 "PKY1" 0.0 "Maximum value of stiffness Kfy/Fznom (negative in ISO/TYDEX axes)"
    pky2 "PKY2" 0.0 "Load at which Kfy reaches its maximum, as a multiple of Fznom"
    pky3 "PKY3" 0.0 "Variation of Kfy/Fznom with camber"
    phy1 "PHY1" 0.0 "Horizontal shift Shy at Fznom"
    phy2 "PHY2" 0.0 "Variation of shift Shy with load"
    phy3 "PHY3" 0.0 "Variation of shift Shy with camber"
    pvy1 "PVY1" 0.0 "Vertical shift Svy/Fz at Fznom"
    pvy2 "PVY2" 0.0 "Variation of shift Svy/Fz with load"
    pvy3 "PVY3" 0.0 "Variation of shift Svy/Fz with camber"
    pvy4 "PVY4" 0.0 "Variation of shift Svy/Fz with camber and load"
    rby1 "RBY1" 0.0 "Slope factor for combined-slip Fy reduction"
    rby2 "RBY2" 0.0 "Variation of slope of Fy reduction with α"
    rby3 "RBY3" 0.0 "Shift term for α in slope of Fy reduction"
    rcy1 "RCY1" 0.0 "Shape factor for combined-slip Fy reduction"
    rey1 "REY1" 0.0 "Curvature factor of combined Fy"
    rey2 "REY2" 0.0 "Curvature factor of combined Fy with load"
    rhy1 "RHY1" 0.0 "Shift factor for combined-slip Fy reduction"
    rhy2 "RHY2" 0.0 "Shift factor for combined-slip Fy reduction with load"
    rvy1 "RVY1" 0.0 "κ-induced side force Svyκ/(μy·Fz) at Fznom"
    rvy2 "RVY2" 0.0 "Variation of Svyκ/(μy·Fz) with load"
    rvy3 "RVY3" 0.0 "Variation of Svyκ/(μy·Fz) with camber"
    rvy4 "RVY4" 0.0 "Variation of Svyκ/(μy·Fz) with α"
    rvy5 "RVY5" 0.0 "Variation of Svyκ/(μy·Fz) with κ"
    rvy6 "RVY6" 0.0 "Variation of Svyκ/(μy·Fz) with atan(κ)"
    pty1 "PTY1" 0.0 "Peak value of relaxation length σα0/R0"
    pty2 "PTY2" 0.0 "Value of Fz/Fznom where σα0 is extreme"
    // [ALIGNING_COEFFICIENTS]
    qbz1 "QBZ1" 0.0 "Trail slope factor Bpt at Fznom"
    qbz2 "QBZ2" 0.0 "Variation of slope Bpt with load"
    qbz3 "QBZ3" 0.0 "Variation of slope Bpt with load squared"
    qbz4 "QBZ4" 0.0 "Variation of slope Bpt with camber"
    qbz5 "QBZ5" 0.0 "Variation of slope Bpt with absolute camber"
    qbz9 "QBZ9" 0.0 "Slope factor Br of residual torque Mzr"
    qbz10 "QBZ10" 0.0 "Slope factor Br of residual torque Mzr (times By·Cy)"
    qcz1 "QCZ1" 0.0 "Shape factor Cpt for pneumatic trail"
    qdz1 "QDZ1" 0.0 "Peak trail Dpt/R0 at Fznom (Dpt = Fz·QDZ1·R0/Fz0)"
    qdz2 "QDZ2" 0.0 "Variation of peak trail with load"
    qdz3 "QDZ3" 0.0 "Variation of peak trail with camber"
    qdz4 "QDZ4" 0.0 "Variation of peak trail with camber squared"
    qdz6 "QDZ6" 0.0 "Peak residual torque Dmr/(Fz·R0)"
    qdz7 "QDZ7" 0.0 "Variation of peak residual torque with load"
    qdz8 "QDZ8" 0.0 "Variation of peak residual torque with camber"
    qdz9 "QDZ9" 0.0 "Variation of peak residual torque with camber and load"
    qez1 "QEZ1" 0.0 "Trail curvature Ept at Fznom"
    qez2 "QEZ2" 0.0 "Variation of curvature Ept with load"
    qez3 "QEZ3" 0.0 "Variation of curvature Ept with load squared"
    qez4 "QEZ4" 0.0 "Variation of curvature Ept with sign of αt"
    qez5 "QEZ5" 0.0 "Variation of Ept with camber and sign of αt"
    qhz1 "QHZ1" 0.0 "Trail horizontal shift Sht at Fznom"
    qhz2 "QHZ2" 0.0 "Variation of shift Sht with load"
    qhz3 "QHZ3" 0.0 "Variation of shift Sht with camber"
    qhz4 "QHZ4" 0.0 "Variation of shift Sht with camber and load"
    ssz1 "SSZ1" 0.0 "Nominal value of s/R0: effect of Fx on Mz"
    ssz2 "SSZ2" 0.0 "Variation of distance s/R0 with Fy/Fznom"
    ssz3 "SSZ3" 0.0 "Variation of distance s/R0 with camber"
    ssz4 "SSZ4" 0.0 "Variation of distance s/R0 with load and camber"
}
