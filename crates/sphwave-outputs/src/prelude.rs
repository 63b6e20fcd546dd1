//! The probes, recorders and writers of a run, in one `use`.

pub use crate::body_motions::MotionRecorder;
pub use crate::frame_readers::VtuFrame;
pub use crate::gauges::{FreeSurfaceGauge, GaugeRecorder};
pub use crate::kernel_samplers::{KernelSampler, Period, Reconstruction};
pub use crate::loads::{LoadProbe, LoadRecorder};
pub use crate::output_folders::OutputFolder;
pub use crate::pressure_probes::{PressureProbe, PressureRecorder};
pub use crate::probes::{Probe, ProbeRecorder};
pub use crate::run_up_probes::{RunUpProbe, RunUpRecorder};
pub use crate::series::{CsvSeries, SampledSeries};
pub use crate::vtk::{ScalarField, VtkFrames};
