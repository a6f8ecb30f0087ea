//! What the state derivative may reuse while it is differenced about one state (the
//! linearisation): each loaded tyre's first-order expansion about its inputs there, and each
//! corner's geometry there, which the columns that leave a corner's travel and the rack alone
//! share bit for bit.

use super::corner::{geometry, CornerGeometry};
use super::model::Corner;
use crate::tyre::{TyreForces, TyreInput, TyreTangent};
use crate::Result;

/// The reusable parts of the state derivative about one state, filled by the first evaluation
/// (which should be at that state).
#[derive(Default)]
pub struct Expansion {
    /// Per corner and force pass (first, second).
    tyres: [[Option<TyreTangent>; 2]; 4],
    /// Per corner: travel, rack travel and the geometry there.
    geometry: [Option<(f64, f64, CornerGeometry)>; 4],
}

/// How the state derivative evaluates tyres and corner geometry.
pub enum DerivativeEval<'a> {
    /// The models themselves.
    Model,
    /// Tyres by their expansion in the [`Expansion`] (taken where a slot is empty; see
    /// [`TyreTangent`]), geometry from it where travel and rack travel are bit-identical.
    About(&'a mut Expansion),
}

impl DerivativeEval<'_> {
    pub(super) fn forces(&mut self, c: &Corner, i: usize, pass: usize, input: &TyreInput) -> TyreForces {
        match self {
            DerivativeEval::Model => c.tyre.forces(input),
            DerivativeEval::About(e) => {
                e.tyres[i][pass].get_or_insert_with(|| TyreTangent::of(&*c.tyre, input)).forces(input)
            }
        }
    }

    pub(super) fn geometry(&mut self, c: &Corner, i: usize, z: f64, rack: f64) -> Result<CornerGeometry> {
        let DerivativeEval::About(e) = self else { return geometry(c, z, rack) };
        match e.geometry[i] {
            Some((z0, r0, g)) if z0.to_bits() == z.to_bits() && r0.to_bits() == rack.to_bits() => Ok(g),
            Some(_) => geometry(c, z, rack),
            None => {
                let g = geometry(c, z, rack)?;
                e.geometry[i] = Some((z, rack, g));
                Ok(g)
            }
        }
    }
}
