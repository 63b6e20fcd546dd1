//! The cases of sphwave, as functions that build and run a [`sphwave::Simulation`], so
//! that the binaries, the tests and the benchmarks all run the same set-up.

pub mod dam_break;
pub mod floating_box;
pub mod plots;
pub mod solitary_beach;
pub mod solitary_box;
pub mod solitary_cylinder;
pub mod solitary_flume;

/// Creates the output folder `out` of an example, refusing one that already holds files
/// unless `force` (write over them) or `resume` (go on from its checkpoints) is given,
/// with a message that names the flags.
pub fn open_output_folder(out: &std::path::Path, force: bool, resume: bool) -> anyhow::Result<()> {
    use anyhow::Context;
    let used = out.exists()
        && std::fs::read_dir(out)
            .with_context(|| format!("reading {}", out.display()))?
            .next()
            .is_some();
    if used && !force && !resume {
        anyhow::bail!(
            "the output folder {} already holds files; pass --force to write over them, --resume to go on from its checkpoints, or --out to choose another",
            out.display()
        );
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))
}
