//! Structure-of-arrays particle storage.

use crate::{Error, InPlacePermuter, Real, Result, Vector};

/// What a particle is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ParticleKind {
    /// A fluid particle: it moves under the momentum equation.
    Fluid,
    /// A boundary particle that never moves (walls, fixed bodies).
    FixedBoundary,
    /// A boundary particle whose motion is prescribed (a wave paddle).
    MovingBoundary,
    /// A boundary particle of a floating body, moved rigidly by the fluid's force on
    /// the body (`sphwave_integrators::FloatingBody`).
    FloatingBoundary,
}

impl ParticleKind {
    /// Whether the particle is a boundary particle (fixed, moving or floating).
    #[inline]
    pub fn is_boundary(self) -> bool {
        !matches!(self, ParticleKind::Fluid)
    }
}

/// The id of the body (fluid block, wall, structure, paddle) a particle belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BodyId(pub u32);

/// The particle state, one array per quantity (structure of arrays).
///
/// All arrays have the same length. Each particle also has a stable `id`, its index at
/// creation, kept through every reordering, so that outputs and diagnostics can name a
/// particle whatever order the solver keeps them in.
#[derive(Debug, Clone, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Particles<const D: usize> {
    /// Positions (m).
    pub position: Vec<Vector<D>>,
    /// Velocities (m/s).
    pub velocity: Vec<Vector<D>>,
    /// Densities (kg/m^3).
    pub density: Vec<Real>,
    /// Pressures (Pa), from the equation of state.
    pub pressure: Vec<Real>,
    /// Masses (kg; in 2D, kg per metre of span).
    pub mass: Vec<Real>,
    /// Fluid, fixed, moving or floating boundary.
    pub kind: Vec<ParticleKind>,
    /// The body each particle belongs to.
    pub body: Vec<BodyId>,
    /// Stable ids: the index of each particle when it was created.
    pub id: Vec<u32>,
}

impl<const D: usize> Particles<D> {
    /// An empty set of particles.
    pub fn new() -> Self {
        crate::assert_supported_dimension::<D>();
        Self::default()
    }

    /// An empty set with room for `n` particles.
    pub fn with_capacity(n: usize) -> Self {
        crate::assert_supported_dimension::<D>();
        Self {
            position: Vec::with_capacity(n),
            velocity: Vec::with_capacity(n),
            density: Vec::with_capacity(n),
            pressure: Vec::with_capacity(n),
            mass: Vec::with_capacity(n),
            kind: Vec::with_capacity(n),
            body: Vec::with_capacity(n),
            id: Vec::with_capacity(n),
        }
    }

    /// The number of particles.
    #[inline]
    pub fn len(&self) -> usize {
        self.position.len()
    }

    /// Whether there are no particles.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }

    /// Appends a particle with zero pressure; its id is its index. Returns that id.
    pub fn push(
        &mut self,
        position: Vector<D>,
        velocity: Vector<D>,
        density: Real,
        mass: Real,
        kind: ParticleKind,
        body: BodyId,
    ) -> u32 {
        let id = self.len() as u32;
        self.position.push(position);
        self.velocity.push(velocity);
        self.density.push(density);
        self.pressure.push(0.0);
        self.mass.push(mass);
        self.kind.push(kind);
        self.body.push(body);
        self.id.push(id);
        id
    }

    /// Frees the arrays' spare room (what they grew into while the particles were
    /// appended): a run's arrays hold their particles for the whole run.
    pub fn shrink_to_fit(&mut self) {
        self.position.shrink_to_fit();
        self.velocity.shrink_to_fit();
        self.density.shrink_to_fit();
        self.pressure.shrink_to_fit();
        self.mass.shrink_to_fit();
        self.kind.shrink_to_fit();
        self.body.shrink_to_fit();
        self.id.shrink_to_fit();
    }

    /// Appends every particle of `other`, giving them fresh ids after the existing ones.
    pub fn append(&mut self, other: &Particles<D>) {
        let base = self.len() as u32;
        self.position.extend_from_slice(&other.position);
        self.velocity.extend_from_slice(&other.velocity);
        self.density.extend_from_slice(&other.density);
        self.pressure.extend_from_slice(&other.pressure);
        self.mass.extend_from_slice(&other.mass);
        self.kind.extend_from_slice(&other.kind);
        self.body.extend_from_slice(&other.body);
        self.id.extend((0..other.len() as u32).map(|k| base + k));
    }

    /// Keeps the particles for which `keep(i)` is true, in their order, and returns how
    /// many were removed.
    pub fn retain_indices(&mut self, mut keep: impl FnMut(usize) -> bool) -> usize {
        let mask: Vec<bool> = (0..self.len()).map(&mut keep).collect();
        let before = self.len();
        retain_by_mask(&mut self.position, &mask);
        retain_by_mask(&mut self.velocity, &mask);
        retain_by_mask(&mut self.density, &mask);
        retain_by_mask(&mut self.pressure, &mask);
        retain_by_mask(&mut self.mass, &mask);
        retain_by_mask(&mut self.kind, &mask);
        retain_by_mask(&mut self.body, &mask);
        retain_by_mask(&mut self.id, &mask);
        before - self.len()
    }

    /// Keeps the particles whose position satisfies `keep`, in their order, and returns
    /// how many were removed (for instance, to cut a body's shape out of a fluid block).
    pub fn retain_by_position(&mut self, mut keep: impl FnMut(&Vector<D>) -> bool) -> usize {
        let mask: Vec<bool> = self.position.iter().map(&mut keep).collect();
        self.retain_indices(|i| mask[i])
    }

    /// Copies particle `i` (with its id) to the end of `other`.
    pub fn copy_particle_to(&self, i: usize, other: &mut Particles<D>) {
        other.position.push(self.position[i]);
        other.velocity.push(self.velocity[i]);
        other.density.push(self.density[i]);
        other.pressure.push(self.pressure[i]);
        other.mass.push(self.mass[i]);
        other.kind.push(self.kind[i]);
        other.body.push(self.body[i]);
        other.id.push(self.id[i]);
    }

    /// The number of particles of the given kind.
    pub fn count_kind(&self, kind: ParticleKind) -> usize {
        self.kind.iter().filter(|&&k| k == kind).count()
    }

    /// The total mass.
    pub fn total_mass(&self) -> Real {
        self.mass.iter().sum()
    }

    /// Checks that all arrays have the same length as the positions.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] naming the first array that differs.
    pub fn check_lengths(&self) -> Result<()> {
        let n = self.len();
        let lengths = [
            ("velocity", self.velocity.len()),
            ("density", self.density.len()),
            ("pressure", self.pressure.len()),
            ("mass", self.mass.len()),
            ("kind", self.kind.len()),
            ("body", self.body.len()),
            ("id", self.id.len()),
        ];
        for (what, found) in lengths {
            if found != n {
                return Err(Error::LengthMismatch {
                    what,
                    found,
                    expected: n,
                });
            }
        }
        Ok(())
    }

    /// Checks that all arrays have the same length and every value is finite, and that
    /// masses and densities are positive.
    pub fn validate(&self) -> Result<()> {
        self.check_lengths()?;
        let n = self.len();
        for i in 0..n {
            let id = self.id[i];
            let vectors = [
                ("position", &self.position[i]),
                ("velocity", &self.velocity[i]),
            ];
            for (quantity, v) in vectors {
                if let Some(&value) = v.iter().find(|c| !c.is_finite()) {
                    return Err(Error::NonFinite {
                        id,
                        quantity,
                        value,
                    });
                }
            }
            let scalars = [
                ("density", self.density[i]),
                ("pressure", self.pressure[i]),
                ("mass", self.mass[i]),
            ];
            for (quantity, value) in scalars {
                if !value.is_finite() {
                    return Err(Error::NonFinite {
                        id,
                        quantity,
                        value,
                    });
                }
            }
            if self.mass[i] <= 0.0 {
                return Err(Error::InvalidParameter {
                    name: "mass",
                    value: self.mass[i],
                    reason: "every particle's mass must be positive",
                });
            }
            if self.density[i] <= 0.0 {
                return Err(Error::InvalidParameter {
                    name: "density",
                    value: self.density[i],
                    reason: "every particle's density must be positive",
                });
            }
        }
        Ok(())
    }

    /// Reorders every array in place so that particle `k` of the result is particle
    /// `order[k]` of the input ([`InPlacePermuter`]: no copy of the arrays; a solver
    /// that keeps one permuter reorders without allocating).
    ///
    /// ```
    /// use sphwave_core::{Vector2, Particles, ParticleKind, BodyId};
    /// let mut p = Particles::<2>::new();
    /// for x in [0.0, 1.0, 2.0] {
    ///     p.push(Vector2::new(x, 0.0), Vector2::zeros(), 1000.0, 1.0, ParticleKind::Fluid, BodyId(0));
    /// }
    /// let mut permuter = sphwave_core::InPlacePermuter::default();
    /// p.permute(&[2, 0, 1], &mut permuter);
    /// assert_eq!(p.id, [2, 0, 1]);
    /// assert_eq!(p.position[0].x, 2.0);
    /// ```
    ///
    /// # Panics
    /// Panics if `order` is not a permutation of the particles' indices.
    pub fn permute(&mut self, order: &[usize], permuter: &mut InPlacePermuter) {
        permuter.apply(&mut self.position, order);
        permuter.apply(&mut self.velocity, order);
        permuter.apply(&mut self.density, order);
        permuter.apply(&mut self.pressure, order);
        permuter.apply(&mut self.mass, order);
        permuter.apply(&mut self.kind, order);
        permuter.apply(&mut self.body, order);
        permuter.apply(&mut self.id, order);
    }
}

/// Keeps `v[i]` where `mask[i]` is true, in order.
pub fn retain_by_mask<T>(v: &mut Vec<T>, mask: &[bool]) {
    let mut k = 0;
    v.retain(|_| {
        let keep = mask[k];
        k += 1;
        keep
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vector3;

    fn three() -> Particles<3> {
        let mut p = Particles::<3>::new();
        for k in 0..3 {
            p.push(
                Vector3::new(k as Real, 0.0, 0.0),
                Vector::zeros(),
                1000.0,
                0.5,
                if k == 0 {
                    ParticleKind::Fluid
                } else {
                    ParticleKind::FixedBoundary
                },
                BodyId(k),
            );
        }
        p
    }

    #[test]
    fn permutation_keeps_each_particle_whole() {
        let mut p = three();
        p.density[1] = 1010.0;
        let mut permuter = InPlacePermuter::default();
        p.permute(&[1, 2, 0], &mut permuter);
        assert_eq!(p.id, [1, 2, 0]);
        assert_eq!(p.density[0], 1010.0);
        assert_eq!(p.body[2], BodyId(0));
        assert_eq!(p.kind[2], ParticleKind::Fluid);
        assert_eq!(p.position[1].x, 2.0);
        assert!(p.validate().is_ok());
    }

    #[test]
    fn validation_names_the_bad_particle() {
        let mut p = three();
        p.density[2] = Real::NAN;
        match p.validate() {
            Err(Error::NonFinite {
                id: 2,
                quantity: "density",
                ..
            }) => {}
            other => panic!("unexpected {other:?}"),
        }
        let mut p = three();
        p.mass.pop();
        assert!(matches!(
            p.validate(),
            Err(Error::LengthMismatch { what: "mass", .. })
        ));
        let mut p = three();
        p.mass[0] = -1.0;
        assert!(matches!(
            p.validate(),
            Err(Error::InvalidParameter { name: "mass", .. })
        ));
    }

    #[test]
    fn append_renumbers_and_sums_mass() {
        let mut p = three();
        let q = three();
        p.append(&q);
        assert_eq!(p.len(), 6);
        assert_eq!(p.id, [0, 1, 2, 3, 4, 5]);
        assert_eq!(p.total_mass(), 3.0);
        assert_eq!(p.count_kind(ParticleKind::FixedBoundary), 4);
        let removed = p.retain_indices(|i| i % 2 == 0);
        assert_eq!(removed, 3);
        assert_eq!(p.id, [0, 2, 4]);
        assert!(p.validate().is_ok());
    }
}
