//! The Weights & Sizing block of Fig. 2.1, with the `(T/W)` coupling to the propulsion.
//!
//! Implementation: [`BuildInputs`], the bottom-up sizing of `launcher-sizing` (thesis
//! chapter 3) in the fixed point on the thrusts of [`crate::vehicle_build`], the default.

use super::PropulsionBlock;
use crate::design::Design;
use crate::vehicle_build::{BuildError, BuildInputs, BuiltLauncher};
use std::fmt::Debug;

/// What the cascade asks of the sizing: a consistent launcher for `design` whose engines
/// are `propulsion`'s, each scaled to the thrust the design's `(T/W)` asks.
pub trait SizingBlock: Debug + Send + Sync {
    /// The launcher: its specification, bottom-up breakdown and engine design records.
    ///
    /// # Errors
    /// [`BuildError`] when the propulsion or the sizing refuses the design, or the coupling
    /// does not converge.
    fn size(
        &self,
        design: &Design,
        propulsion: &dyn PropulsionBlock,
    ) -> Result<BuiltLauncher, BuildError>;
}

impl SizingBlock for BuildInputs {
    fn size(
        &self,
        design: &Design,
        propulsion: &dyn PropulsionBlock,
    ) -> Result<BuiltLauncher, BuildError> {
        self.build_with(design, propulsion)
    }
}
