//! Reading a run's ParaView frames back: the particles' positions and scalar fields of
//! one `.vtu` file, for pictures and post-processing in Rust.

use crate::{Error, Result};
use sphwave_core::{ParticleKind, Real};
use std::path::Path;
use vtkio::model::{Attribute, DataSet, ElementType};

/// One frame as [`crate::vtk::VtkFrames`] wrote it: the particles' points and every
/// one-component field (`id`, `kind`, `body`, `density`, `pressure`, `speed`,
/// `vorticity`, ...), in the file's particle order.
///
/// ```
/// use sphwave_outputs::{frame_readers::VtuFrame, vtk::vtu_bytes};
/// use sphwave::core::{BodyId, ParticleKind, Particles, Vector2};
///
/// let mut p = Particles::<2>::new();
/// p.push(Vector2::new(0.5, 0.25), Vector2::zeros(), 1000.0, 1.0, ParticleKind::Fluid, BodyId(0));
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("f.vtu");
/// std::fs::write(&path, vtu_bytes(&p, &[]).unwrap()).unwrap();
/// let frame = VtuFrame::read(&path).unwrap();
/// assert_eq!(frame.xz(), vec![(0.5, 0.25)]);
/// assert_eq!(frame.kinds().unwrap(), vec![ParticleKind::Fluid]);
/// assert_eq!(frame.scalar("density").unwrap(), &[1000.0][..]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct VtuFrame {
    /// Each particle's point (x, y, z); a 2D run's (x, z) is stored as (x, 0, z).
    pub points: Vec<[Real; 3]>,
    /// The one-component fields, by name, one value per particle.
    pub scalars: Vec<(String, Vec<Real>)>,
}

impl VtuFrame {
    /// Reads the `.vtu` file at `path`.
    ///
    /// # Errors
    /// [`Error::Content`] naming the file: it cannot be read or parsed, is not an
    /// unstructured grid, or a field's length differs from the number of points.
    pub fn read(path: &Path) -> Result<Self> {
        let fail = |message: String| Error::content(path, message);
        let vtk = vtkio::Vtk::import(path).map_err(|e| fail(e.to_string()))?;
        let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
            return Err(fail("not an unstructured grid (a sphwave frame)".into()));
        };
        let mut frame = Self {
            points: Vec::new(),
            scalars: Vec::new(),
        };
        for piece in &pieces {
            let piece = piece
                .load_piece_data(path.parent())
                .map_err(|e| fail(e.to_string()))?;
            let xyz: Vec<Real> = piece
                .points
                .cast_into()
                .ok_or_else(|| fail("the points are not numbers".into()))?;
            let first = frame.points.len();
            frame
                .points
                .extend(xyz.chunks_exact(3).map(|c| [c[0], c[1], c[2]]));
            let n = frame.points.len() - first;
            for attribute in &piece.data.point {
                let Attribute::DataArray(array) = attribute else {
                    continue;
                };
                // Written as scalars; XML without a `Scalars` tag reads back generic.
                if !matches!(
                    array.elem,
                    ElementType::Scalars { num_comp: 1, .. } | ElementType::Generic(1)
                ) {
                    continue;
                }
                let values: Vec<Real> = array
                    .data
                    .cast_into()
                    .ok_or_else(|| fail(format!("field `{}` is not numbers", array.name)))?;
                if values.len() != n {
                    return Err(fail(format!(
                        "field `{}` has {} values for {n} points",
                        array.name,
                        values.len()
                    )));
                }
                match frame
                    .scalars
                    .iter_mut()
                    .find(|(name, _)| *name == array.name)
                {
                    Some((_, all)) => all.extend(values),
                    None if first == 0 => frame.scalars.push((array.name.clone(), values)),
                    None => return Err(fail(format!("field `{}` missing in a piece", array.name))),
                }
            }
        }
        Ok(frame)
    }

    /// The field `name`, if the frame has it.
    pub fn scalar(&self, name: &str) -> Option<&[Real]> {
        self.scalars
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    }

    /// The names of the frame's fields.
    pub fn scalar_names(&self) -> Vec<&str> {
        self.scalars.iter().map(|(n, _)| n.as_str()).collect()
    }

    /// The particles' (x, z): a 2D run's plane.
    pub fn xz(&self) -> Vec<(Real, Real)> {
        self.points.iter().map(|p| (p[0], p[2])).collect()
    }

    /// The particles' kinds, from the field `kind` (0 fluid, 1 fixed boundary, 2
    /// moving boundary, 3 floating boundary), or `None` if the frame has no such field or another value.
    pub fn kinds(&self) -> Option<Vec<ParticleKind>> {
        self.scalar("kind")?
            .iter()
            .map(|&k| match k as u8 {
                0 => Some(ParticleKind::Fluid),
                1 => Some(ParticleKind::FixedBoundary),
                2 => Some(ParticleKind::MovingBoundary),
                3 => Some(ParticleKind::FloatingBoundary),
                _ => None,
            })
            .collect()
    }
}
