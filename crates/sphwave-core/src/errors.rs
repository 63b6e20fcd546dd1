//! The errors of the model: parameters, particles, geometry and grids. Each layer
//! above has its own enum that holds this one (`sphwave::Error` adds files and
//! checkpoints, `sphwave_outputs::Error` the outputs, `sphwave_scenarios::Error` scenario
//! files and runs).

use crate::Real;

/// A specialised `Result` whose error is [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong in the model's crates (core, kernels, neighbours,
/// fluid, boundaries, integrators, wave makers) and in stepping a simulation.
///
/// Each variant carries the context needed to find the cause: the parameter's name and
/// value, the particle's id and position, and so on.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is outside its valid range (a negative spacing, a NaN, ...).
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// Its value.
        value: Real,
        /// What was expected.
        reason: &'static str,
    },
    /// A particle lies outside the region that a grid or domain covers.
    #[error("particle {id} at {position:?} is outside the domain {min:?} .. {max:?}")]
    ParticleOutsideDomain {
        /// The particle's stable id.
        id: u32,
        /// Its position.
        position: Vec<Real>,
        /// The domain's lower corner.
        min: Vec<Real>,
        /// The domain's upper corner.
        max: Vec<Real>,
    },
    /// A particle holds a NaN or an infinite value.
    #[error("particle {id} has a non-finite {quantity}: {value}")]
    NonFinite {
        /// The particle's stable id.
        id: u32,
        /// The quantity that is not finite ("position", "density", ...).
        quantity: &'static str,
        /// The offending value.
        value: Real,
    },
    /// Arrays that must have the same length do not.
    #[error("length mismatch: {what} has {found} entries, expected {expected}")]
    LengthMismatch {
        /// Which array.
        what: &'static str,
        /// Its length.
        found: usize,
        /// The length it must have.
        expected: usize,
    },
    /// A boundary particle had to be excluded from the computation: the walls would leak,
    /// so the run cannot go on.
    #[error("boundary particle {id} at {position:?} failed: {reason}")]
    BoundaryParticleLost {
        /// The particle's stable id.
        id: u32,
        /// Its position.
        position: Vec<Real>,
        /// Why it was excluded.
        reason: &'static str,
    },
    /// A floating body reached another boundary (a wall, the bed, another body): there
    /// is no contact model, so it would pass through it, and the run stops.
    #[error(
        "floating body {body} touched boundary body {other} at {position:?} at t = {time} s (a particle within one dp of the other's: their surfaces touch): sphwave has no contact model"
    )]
    FloatingBodyContact {
        /// The floating body's id.
        body: u32,
        /// The body it touched.
        other: u32,
        /// Where: the floating body's particle.
        position: Vec<Real>,
        /// When (s).
        time: Real,
    },
    /// A geometry that cannot be built: a polygon that crosses itself, an edge of zero
    /// length, too few vertices, ...
    #[error("invalid geometry: {reason}")]
    InvalidGeometry {
        /// What is wrong, with the vertex or edge numbers.
        reason: String,
    },
    /// A grid would need more cells than can be addressed or stored.
    #[error("the grid would need {cells} cells, more than the limit of {limit}")]
    TooManyCells {
        /// The number of cells asked for.
        cells: u128,
        /// The largest number allowed.
        limit: usize,
    },
    /// A saved state (a checkpoint's) that cannot be this simulation's: other
    /// particles, another total mass, a time that is not finite, ...
    #[error("the saved state cannot be this simulation's: {reason}")]
    StateMismatch {
        /// What differs.
        reason: String,
    },
    /// A run decomposed over several ranks cannot go on: a collective step failed on
    /// another rank (which reports its own error), a message between ranks was
    /// malformed, or the case cannot be decomposed.
    #[error("domain decomposition: {reason}")]
    Decomposition {
        /// What failed, and on which rank.
        reason: String,
    },
}
