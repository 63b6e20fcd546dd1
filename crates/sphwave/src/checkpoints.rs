//! Checkpoints: the whole state of a run in a versioned binary file with a checksum,
//! written atomically, from which [`crate::Simulation::restore`] goes on bit for bit.
//!
//! Layout (little endian): the magic `SPHWCKPT`, the format version (u32), the
//! dimension (u32), the payload's length (u64), the payload, and the CRC-32 (IEEE) of
//! everything before it (u32). The payload is the [`Checkpoint`] through serde in
//! [postcard](https://docs.rs/postcard)'s format (reals as their eight IEEE bytes, so
//! bit for bit; lengths and counts as varints): the integrator's state (every particle
//! field in the solver's order, the rates and stashes, the motions' origins, the
//! floating bodies' rigid state, the time and the step), the neighbour grid's build
//! positions (so that the restored run sorts and sums exactly as the uninterrupted one),
//! the excluded particles and counters, and
//! an opaque block for the caller's own state (gauges, outputs).

use crate::ExclusionCounts;
use crate::{Error, Result};
use sphwave_core::{Particles, Vector};
use sphwave_integrators::State;
use std::path::Path;
use std::path::PathBuf;

/// The file's first eight bytes.
pub const CHECKPOINT_MAGIC: &[u8; 8] = b"SPHWCKPT";
/// The format version this build writes and reads.
pub const CHECKPOINT_VERSION: u32 = 3;

/// The whole state of a run.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Checkpoint<const D: usize> {
    /// The integrator's state: particles, rates, stashes, origins, time, step.
    pub state: State<D>,
    /// The positions the neighbour grid was last built from (in the state's order), or
    /// empty if it must be rebuilt.
    pub grid_positions: Vec<Vector<D>>,
    /// How many times the grid had been rebuilt.
    pub rebuilds: u64,
    /// The excluded fluid particles.
    pub excluded: Particles<D>,
    /// Exclusions by cause.
    pub exclusions: ExclusionCounts,
    /// Steps held at the time-step floor.
    pub clamped_steps: u64,
    /// The caller's own state, opaque here.
    pub extra: Vec<u8>,
}

impl<const D: usize> Checkpoint<D> {
    /// The file's bytes.
    ///
    /// # Errors
    /// [`Error::Encode`] if serde refuses the state (it holds only numbers and
    /// vectors of known length, so this would be a bug in a serde implementation).
    pub fn to_bytes(&self) -> Result<Vec<u8>> {
        let payload = postcard::to_stdvec(self).map_err(|e| Error::Encode {
            what: "a checkpoint",
            message: e.to_string(),
        })?;
        let mut out = Vec::with_capacity(payload.len() + 28);
        out.extend_from_slice(CHECKPOINT_MAGIC);
        out.extend_from_slice(&CHECKPOINT_VERSION.to_le_bytes());
        out.extend_from_slice(&(D as u32).to_le_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        let crc = crc32fast::hash(&out);
        out.extend_from_slice(&crc.to_le_bytes());
        Ok(out)
    }

    /// Reads a checkpoint from its bytes; `path` names it in errors.
    ///
    /// # Errors
    /// [`Error::Checkpoint`] for another file type, another format version or
    /// dimension, a wrong checksum (corruption) or a truncated file. Nothing is loaded
    /// unless every check passes.
    pub fn from_bytes(bytes: &[u8], path: impl Into<PathBuf>) -> Result<Self> {
        let path = path.into();
        let refuse = |reason: String| Error::Checkpoint {
            path: path.clone(),
            reason,
        };
        if bytes.len() < 28 || &bytes[..8] != CHECKPOINT_MAGIC {
            return Err(refuse(String::from(
                "not a sphwave checkpoint (no SPHWCKPT header)",
            )));
        }
        let word = |at: usize| {
            let mut w = [0; 4];
            w.copy_from_slice(&bytes[at..at + 4]);
            u32::from_le_bytes(w)
        };
        let version = word(8);
        if version != CHECKPOINT_VERSION {
            return Err(refuse(format!(
                "format version {version}, but this build reads version {CHECKPOINT_VERSION}"
            )));
        }
        let dim = word(12);
        if dim as usize != D {
            return Err(refuse(format!("a {dim}D checkpoint, not {D}D")));
        }
        let len = u64::from(word(16)) | (u64::from(word(20)) << 32);
        if len != (bytes.len() - 28) as u64 {
            return Err(refuse(format!(
                "the payload should be {len} bytes but the file holds {} (truncated or padded)",
                bytes.len() - 28
            )));
        }
        let (body, crc) = bytes.split_at(bytes.len() - 4);
        let mut c = [0; 4];
        c.copy_from_slice(crc);
        if crc32fast::hash(body) != u32::from_le_bytes(c) {
            return Err(refuse(String::from(
                "the checksum does not match (corrupted)",
            )));
        }
        let mut reader = postcard::Deserializer::from_bytes(&body[24..]);
        let parsed: Self = serde_path_to_error::deserialize(&mut reader).map_err(|e| {
            refuse(format!(
                "{}: {}",
                part::<D>(e.path()),
                decode_failure(e.inner())
            ))
        })?;
        if !reader.finalize().is_ok_and(|rest| rest.is_empty()) {
            return Err(refuse(String::from("bytes left over after the payload")));
        }
        parsed.check_lengths().map_err(refuse)?;
        Ok(parsed)
    }

    /// Every per-particle array of the state as long as its particles, and the
    /// particles' own arrays alike (a decoded file may hold anything).
    fn check_lengths(&self) -> std::result::Result<(), String> {
        for p in [&self.state.particles, &self.excluded] {
            if p.check_lengths().is_err() {
                return Err(String::from("the particle fields differ in length"));
            }
        }
        let s = &self.state;
        let n = s.particles.len();
        let vectors: [&[Vector<D>]; 4] = [
            &s.acceleration,
            &s.stash_position,
            &s.stash_velocity,
            &s.origin,
        ];
        if vectors.iter().any(|v| v.len() != n)
            || s.density_rate.len() != n
            || s.stash_density.len() != n
        {
            return Err(String::from("the state's fields differ in length"));
        }
        Ok(())
    }

    /// Writes the checkpoint to `path` atomically.
    pub fn write(&self, path: impl AsRef<Path>) -> Result<()> {
        crate::files::write_atomic(path, &self.to_bytes()?)
    }

    /// Reads a checkpoint file.
    ///
    /// # Errors
    /// An I/O error, or [`Checkpoint::from_bytes`]'s.
    pub fn read(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        Self::from_bytes(&bytes, path)
    }
}

/// What postcard's refusal means for a checkpoint's reader.
fn decode_failure(e: &postcard::Error) -> String {
    match e {
        postcard::Error::DeserializeUnexpectedEnd => {
            String::from("the data ends early (truncated)")
        }
        e => format!("does not decode ({e})"),
    }
}

/// The part of a checkpoint that `path` points at, by name: postcard keeps no field
/// names, so serde's path is a list of indices, which this names from the structs'
/// own field lists (`state.particles.position[972]`).
fn part<const D: usize>(path: &serde_path_to_error::Path) -> String {
    let mut fields = field_names::<Checkpoint<D>>();
    let mut out = String::new();
    for segment in path.iter() {
        let serde_path_to_error::Segment::Seq { index } = segment else {
            out.push_str(&format!(".{segment}"));
            continue;
        };
        match fields.get(*index) {
            Some(name) => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(name);
                fields = match *name {
                    "state" => field_names::<State<D>>(),
                    "particles" | "excluded" => field_names::<Particles<D>>(),
                    "exclusions" => field_names::<ExclusionCounts>(),
                    _ => &[],
                };
            }
            None => out.push_str(&format!("[{index}]")),
        }
    }
    if out.is_empty() {
        out.push_str("the payload");
    }
    out
}

/// The names of a struct's fields, as its `Deserialize` lists them (an empty list for
/// anything else).
fn field_names<'de, T: serde::Deserialize<'de>>() -> &'static [&'static str] {
    use serde::de::{Error as _, Visitor, value::Error};
    /// A deserializer that only records the fields it is asked for.
    struct Introspect<'a>(&'a mut &'static [&'static str]);
    impl<'de> serde::Deserializer<'de> for Introspect<'_> {
        type Error = Error;
        fn deserialize_any<V: Visitor<'de>>(self, _: V) -> std::result::Result<V::Value, Error> {
            Err(Error::custom("not a struct"))
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> std::result::Result<V::Value, Error> {
            *self.0 = fields;
            Err(Error::custom("only its fields were wanted"))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes
            byte_buf option unit unit_struct newtype_struct seq tuple tuple_struct map enum
            identifier ignored_any
        }
    }
    let mut names: &'static [&'static str] = &[];
    let _ = T::deserialize(Introspect(&mut names));
    names
}
