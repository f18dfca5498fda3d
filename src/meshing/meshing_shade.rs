//! The light a region of a receiver gets.

/// How much of the light a region of the subdivided mesh sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
pub enum Shade {
    /// The whole light is visible.
    Lit,
    /// Part of an area light is visible (soft shadows).
    Penumbra,
    /// No part of the light is visible (or the face is turned away from it).
    Umbra,
}

impl Shade {
    /// The OBJ material name the subdivided mesh uses for this shade.
    #[must_use]
    pub fn material(self) -> &'static str {
        match self {
            Shade::Lit => "lit",
            Shade::Penumbra => "penumbra",
            Shade::Umbra => "umbra",
        }
    }
}
