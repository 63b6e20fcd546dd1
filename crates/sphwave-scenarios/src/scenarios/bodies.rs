//! `[[body]]`: fixed and floating bodies (boxes, polygons, cylinders, STL meshes),
//! their floating fields and their outlines; checked for their shape, their names and
//! their place in the domain.

use super::checker::Checker;
use super::coordinates::{AxisName, Coordinates, optional_points, v2};
use super::outlines::{Outline, folder_of};
use super::{RESERVED_TANK, RESERVED_WAVE_MAKER, Scenario};
use crate::errors::Error;
use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};
use sphwave::boundaries::{Polygon, TriangleMesh};
use sphwave::core::{Real, Vector3};
use sphwave::integrators::{BodyMass, Constraints};

/// `[[body]]`: a fixed body of boundary particles filling the rectangle (in 3D the box)
/// `min .. max`, the polygon through `points` (2D only), or the circular cylinder of
/// `radius` from `base` along `axis` (`sphwave::boundaries::Cylinder`; in 2D the circle
/// of `radius` about `base`).
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// Its name (for load probes).
    pub name: String,
    /// The lower corner of a rectangular body (m), with `max`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Coordinates>,
    /// The upper corner of a rectangular body (m), with `min`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Coordinates>,
    /// The vertices (x, z) of a polygonal body (m), in either orientation, the first not
    /// repeated at the end (`sphwave::boundaries::Polygon`); instead of `min` and `max`.
    #[serde(
        default,
        deserialize_with = "optional_points",
        skip_serializing_if = "Option::is_none"
    )]
    pub points: Option<Vec<[Real; 2]>>,
    /// A cylinder's radius (m), with `base`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<Real>,
    /// A cylinder's base (m): the centre of its lower end cap along the axis; in 2D the
    /// circle's centre.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<Coordinates>,
    /// A cylinder's axis: `"z"` (vertical, a pile), `"x"` or `"y"` (horizontal); in 2D
    /// only `"y"`, across the x-z plane (the default there).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis: Option<AxisName>,
    /// A cylinder's length along its axis (m; 3D only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<Real>,
    /// A closed triangle mesh's STL file (binary or ASCII; 3D only), its path relative
    /// to the scenario file's folder (`sphwave::boundaries::TriangleMesh`): refused
    /// unless watertight.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stl: Option<String>,
    /// The factor from the STL file's units to metres (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<Real>,
    /// Where the STL file's origin is placed (m; default the origin).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Coordinates>,
    /// Whether the body floats, moved by the fluid's force and gravity
    /// (`sphwave::integrators::FloatingBody`); default false, a fixed body. A floating
    /// body needs `density` or `mass`.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub floating: bool,
    /// A floating body's density (kg/m^3): its mass is this times its particles'
    /// volume, N dp^D (DualSPHysics's `rhopbody`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<Real>,
    /// A floating body's mass (kg; in 2D kg per metre of span), instead of `density`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<Real>,
    /// A floating body's centre of mass (m; default its particles' mean position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centre: Option<Coordinates>,
    /// A floating body's inertia about its centre of mass: in 2D the number I_yy
    /// (kg m^2 per metre of span), in 3D `[I_xx, I_yy, I_zz]` or
    /// `[I_xx, I_yy, I_zz, I_xy, I_xz, I_yz]` (kg m^2); default its particles', each a
    /// lattice cell of mass M / N.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<InertiaField>,
    /// The degrees of freedom a floating body is held in: any of `"surge"`, `"sway"`,
    /// `"heave"` (translation along x, y, z), `"roll"`, `"pitch"`, `"yaw"` (rotation
    /// about x, y, z). In 2D only surge, heave and pitch exist.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub constraints: Vec<Freedom>,
}

/// A floating body's inertia in a scenario file: one number (2D's I_yy) or a list.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(untagged)]
pub enum InertiaField {
    /// I_yy of a 2D body (kg m^2 per metre of span).
    Planar(Real),
    /// The three moments, or the three moments and the three products, of a 3D body.
    Tensor(Vec<Real>),
}

/// A rigid body's degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Freedom {
    /// Translation along x.
    Surge,
    /// Translation along y.
    Sway,
    /// Translation along z.
    Heave,
    /// Rotation about x.
    Roll,
    /// Rotation about y.
    Pitch,
    /// Rotation about z.
    Yaw,
}

/// What the scenario says of a floating body, checked: how its mass is given, its
/// centre, inertia and constraints.
#[derive(Debug, Clone, PartialEq)]
pub struct FloatingFields {
    /// Its mass or density.
    pub mass: BodyMass,
    /// Its centre of mass, if given.
    pub centre: Option<Coordinates>,
    /// Its inertia tensor about the centre (kg m^2), if given.
    pub inertia: Option<Matrix3<Real>>,
    /// The fixed degrees of freedom.
    pub constraints: Constraints,
}

impl Body {
    /// The floating fields, checked (`None` for a fixed body), with the field at fault
    /// and why: floating fields on a fixed body, neither or both of `density` and
    /// `mass`, a value that is not positive, an inertia of the wrong size for the
    /// dimension `d`, a constraint that does not exist in 2D.
    pub fn floating_fields(
        &self,
        d: usize,
    ) -> Result<Option<FloatingFields>, (&'static str, String)> {
        if !self.floating {
            let stray = [
                ("density", self.density.is_some()),
                ("mass", self.mass.is_some()),
                ("centre", self.centre.is_some()),
                ("inertia", self.inertia.is_some()),
                ("constraints", !self.constraints.is_empty()),
            ];
            if let Some((field, _)) = stray.iter().find(|s| s.1) {
                return Err((
                    field,
                    String::from("only a floating body (`floating = true`) has this"),
                ));
            }
            return Ok(None);
        }
        let positive = |field: &'static str, v: Real| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err((field, format!("must be a finite number above 0, not {v}")))
            }
        };
        let mass = match (self.density, self.mass) {
            (Some(rho), None) => BodyMass::Density(positive("density", rho)?),
            (None, Some(m)) => BodyMass::Mass(positive("mass", m)?),
            _ => {
                return Err((
                    if self.mass.is_some() {
                        "mass"
                    } else {
                        "floating"
                    },
                    String::from("a floating body needs one of `density` and `mass`"),
                ));
            }
        };
        if let Some(c) = self.centre.as_ref().filter(|c| c.dimension() != d) {
            return Err((
                "centre",
                format!(
                    "a {d}D scenario's point has {d} components, not {}",
                    c.dimension()
                ),
            ));
        }
        let inertia = match &self.inertia {
            None => None,
            Some(field) => Some(inertia_tensor(field, d).map_err(|reason| ("inertia", reason))?),
        };
        let mut constraints = Constraints::free();
        for f in &self.constraints {
            let (translation, axis) = match f {
                Freedom::Surge => (true, 0),
                Freedom::Sway => (true, 1),
                Freedom::Heave => (true, 2),
                Freedom::Roll => (false, 0),
                Freedom::Pitch => (false, 1),
                Freedom::Yaw => (false, 2),
            };
            let in_plane = matches!(f, Freedom::Surge | Freedom::Heave | Freedom::Pitch);
            if d == 2 && !in_plane {
                return Err((
                    "constraints",
                    format!(
                        "\"{}\" is out of the x-z plane: a 2D body has \"surge\", \"heave\" and \"pitch\" only",
                        format!("{f:?}").to_lowercase()
                    ),
                ));
            }
            if translation {
                constraints.fixed_translation[axis] = true;
            } else {
                constraints.fixed_rotation[axis] = true;
            }
        }
        Ok(Some(FloatingFields {
            mass,
            centre: self.centre.clone(),
            inertia,
            constraints,
        }))
    }
}

/// The inertia tensor a scenario gives: I_yy in 2D (the other moments, which a 2D body
/// never uses, set to it), the diagonal or the six components in 3D; symmetric,
/// finite, with positive moments.
fn inertia_tensor(field: &InertiaField, d: usize) -> Result<Matrix3<Real>, String> {
    let m = match (field, d) {
        (InertiaField::Planar(iyy), 2) => Matrix3::from_diagonal_element(*iyy),
        (InertiaField::Tensor(c), 3) if c.len() == 3 => {
            Matrix3::from_diagonal(&Vector3::new(c[0], c[1], c[2]))
        }
        (InertiaField::Tensor(c), 3) if c.len() == 6 => Matrix3::new(
            c[0], c[3], c[4], //
            c[3], c[1], c[5], //
            c[4], c[5], c[2],
        ),
        (InertiaField::Planar(_), _) => {
            return Err(String::from(
                "a 3D body's inertia is [I_xx, I_yy, I_zz] or [I_xx, I_yy, I_zz, I_xy, I_xz, I_yz]",
            ));
        }
        (InertiaField::Tensor(_), 2) => {
            return Err(String::from("a 2D body's inertia is one number, I_yy"));
        }
        (InertiaField::Tensor(c), _) => {
            return Err(format!(
                "give 3 moments or 3 moments and 3 products, not {} numbers",
                c.len()
            ));
        }
    };
    if m.iter().any(|c| !c.is_finite()) || (0..3).any(|a| m[(a, a)] <= 0.0) {
        return Err(String::from("the moments must be finite and above 0"));
    }
    Ok(m)
}

impl Body {
    /// The body's outline: its rectangle, its polygon, its cylinder or its mesh (an STL
    /// file's path taken from `dir`, the scenario file's folder), with the field at fault
    /// and why if it has none, more than one, or an invalid one.
    pub fn outline(&self, dir: &std::path::Path) -> Result<Outline, (&'static str, String)> {
        let cylinder = self.radius.is_some() || self.base.is_some();
        let rectangle = self.min.is_some() || self.max.is_some();
        let given = [
            rectangle,
            self.points.is_some(),
            cylinder,
            self.stl.is_some(),
        ];
        if given.iter().filter(|&&g| g).count() > 1 {
            let field = if self.stl.is_some() {
                "stl"
            } else if cylinder {
                "radius"
            } else {
                "points"
            };
            return Err((
                field,
                String::from(
                    "give one shape: `min` and `max` (a box), `points` (a polygon), `radius` and `base` (a cylinder), or `stl` (a mesh)",
                ),
            ));
        }
        if !cylinder && (self.axis.is_some() || self.length.is_some()) {
            let field = if self.axis.is_some() {
                "axis"
            } else {
                "length"
            };
            return Err((
                field,
                String::from("only a cylinder (`radius` and `base`) has this"),
            ));
        }
        if self.stl.is_none() && (self.scale.is_some() || self.offset.is_some()) {
            let field = if self.scale.is_some() {
                "scale"
            } else {
                "offset"
            };
            return Err((field, String::from("only a mesh (`stl`) has this")));
        }
        if let Some(file) = &self.stl {
            return self.mesh(&dir.join(file));
        }
        match (&self.min, &self.max, &self.points) {
            (Some(min), Some(max), None) => Ok(Outline::Rectangle {
                min: min.clone(),
                max: max.clone(),
            }),
            (None, None, Some(points)) => {
                let vertices = points.iter().map(|&p| v2(p)).collect();
                Polygon::new(vertices)
                    .map(Outline::Polygon)
                    .map_err(|e| ("points", e.to_string()))
            }
            _ if cylinder => self.cylinder(),
            _ => Err((
                if self.min.is_some() { "max" } else { "min" },
                String::from(
                    "a body needs `min` and `max` (a box), `points` (a polygon), `radius` and `base` (a cylinder), or `stl` (a mesh)",
                ),
            )),
        }
    }

    /// A mesh's outline, read from the STL file at `path`, scaled and placed.
    fn mesh(&self, path: &std::path::Path) -> Result<Outline, (&'static str, String)> {
        let scale = self.scale.unwrap_or(1.0);
        if !(scale.is_finite() && scale > 0.0) {
            return Err((
                "scale",
                format!("must be a finite number above 0, not {scale}"),
            ));
        }
        let offset = self
            .offset
            .as_ref()
            .map_or_else(sphwave::core::Vector3::zeros, |o| o.vector::<3>());
        if offset.iter().any(|c| !c.is_finite()) {
            return Err(("offset", String::from("must be finite")));
        }
        let file =
            std::fs::File::open(path).map_err(|e| ("stl", format!("{}: {e}", path.display())))?;
        TriangleMesh::read_stl(&mut std::io::BufReader::new(file), scale, offset)
            .map(Outline::Mesh)
            .map_err(|e| ("stl", format!("{}: {e}", path.display())))
    }

    /// A cylinder's outline, checked for the dimension of its base.
    fn cylinder(&self) -> Result<Outline, (&'static str, String)> {
        let (Some(radius), Some(base)) = (self.radius, &self.base) else {
            let field = if self.radius.is_some() {
                "base"
            } else {
                "radius"
            };
            return Err((
                field,
                String::from("a cylinder needs both `radius` and `base`"),
            ));
        };
        let d = base.dimension();
        let axis = match (self.axis, d) {
            (Some(a), _) => a,
            (None, 2) => AxisName::Y,
            (None, _) => {
                return Err((
                    "axis",
                    String::from("a 3D cylinder needs its `axis`: \"x\", \"y\" or \"z\""),
                ));
            }
        };
        let length = match (self.length, d) {
            (Some(_), 2) => {
                return Err((
                    "length",
                    String::from(
                        "a 2D cylinder is a circle across the x-z plane: it has no length",
                    ),
                ));
            }
            (Some(l), _) => l,
            (None, 2) => Real::INFINITY,
            (None, _) => return Err(("length", String::from("a 3D cylinder needs its `length`"))),
        };
        let outline = Outline::Cylinder {
            axis: axis.into(),
            base: base.clone(),
            radius,
            length,
        };
        // Checked now, for the base's dimension (a mismatch with the domain's is refused
        // by `Scenario::dimension`).
        let checked = match d {
            2 => outline.cylinder::<2>().map(|_| ()),
            _ => outline.cylinder::<3>().map(|_| ()),
        };
        let field = if d == 2 && axis != AxisName::Y {
            "axis"
        } else if !(radius.is_finite() && radius > 0.0) {
            "radius"
        } else if d == 3 && !(length.is_finite() && length > 0.0) {
            "length"
        } else {
            "base"
        };
        checked.map(|_| outline).map_err(|e| (field, e.to_string()))
    }
}

impl Scenario {
    /// Checks each body's shape and floating fields, in file order; returns their
    /// outlines.
    pub(super) fn check_body_shapes(
        &self,
        c: &Checker<'_>,
        path: &str,
        d: usize,
    ) -> Result<Vec<Outline>, Error> {
        let mut outlines = Vec::with_capacity(self.body.len());
        for (k, b) in self.body.iter().enumerate() {
            let outline = b
                .outline(&folder_of(path))
                .map_err(|(field, reason)| c.fail(&format!("body.{field}"), &b.name, &reason))?;
            if let Outline::Rectangle { min, max } = &outline {
                c.rectangle(&format!("body[{k}]"), min, max)?;
            }
            b.floating_fields(d)
                .map_err(|(field, reason)| c.fail(&format!("body.{field}"), &b.name, &reason))?;
            if b.floating && !self.domain.periodic.is_empty() {
                return Err(c.fail(
                    "body.floating",
                    &b.name,
                    "floating bodies are not supported across periodic boundaries",
                ));
            }
            outlines.push(outline);
        }
        Ok(outlines)
    }

    /// Checks the bodies' names (each once, none reserved) and that each lies inside
    /// the domain.
    pub(super) fn check_body_placement(
        &self,
        c: &Checker<'_>,
        d: usize,
        outlines: &[Outline],
    ) -> Result<(), Error> {
        let (dmin, dmax) = (self.domain.min.as_slice(), self.domain.max.as_slice());
        let mut names = std::collections::HashSet::new();
        for (b, outline) in self.body.iter().zip(outlines) {
            if !names.insert(b.name.as_str()) {
                return Err(c.fail("body.name", &b.name, "two bodies share this name"));
            }
            if [RESERVED_TANK, RESERVED_WAVE_MAKER].contains(&b.name.as_str()) {
                return Err(c.fail(
                    "body.name",
                    &b.name,
                    "a reserved name (a load probe's name for the tank or the paddle)",
                ));
            }
            let (lo, hi) = outline.bounds();
            if !(0..d).all(|a| lo[a] >= dmin[a] && hi[a] <= dmax[a]) {
                let field = match outline {
                    Outline::Polygon(_) => "body.points",
                    Outline::Mesh(_) => "body.stl",
                    Outline::Cylinder { .. } => "body.base",
                    Outline::Rectangle { .. } => "body.max",
                };
                return Err(c.fail(
                    field,
                    format!("{lo:?} .. {hi:?}"),
                    &format!("body `{}` lies (partly) outside the domain", b.name),
                ));
            }
        }
        Ok(())
    }
}
