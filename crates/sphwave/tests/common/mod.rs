//! Shared set-ups for the solver tests.
#![allow(dead_code)]

use sphwave::{parameters::Parameters, parameters::SmoothingLength, parameters::SoundSpeed};
use sphwave_boundaries::{Lattice, TankFaces};
use sphwave_core::{BodyId, Particles, Real, Vector};
use sphwave_fluid::{EquationOfState, HydrostaticStart, Tait};
use sphwave_kernels::WendlandC2;

pub const FLUID: BodyId = BodyId(0);
pub const WALLS: BodyId = BodyId(1);

/// A still tank: water of depth `depth` filling a tank `width` wide (and deep in 3D),
/// walls `layers` thick on the bottom and sides, hydrostatic densities in water and
/// walls (the default [`HydrostaticStart`]). Returns particles, parameters and the domain.
pub fn still_tank<const D: usize>(
    depth: Real,
    width: Real,
    dp: Real,
    layers: usize,
    coefsound: Real,
) -> (Particles<D>, Parameters, Vector<D>, Vector<D>) {
    still_tank_from::<D>(
        depth,
        width,
        dp,
        layers,
        coefsound,
        1.0,
        HydrostaticStart::default(),
    )
}

/// [`still_tank`] with h = `coefh` sqrt(D) dp, and the water and walls put on the
/// lattice as `start` says, in the balance of Wendland C2 with that h.
pub fn still_tank_from<const D: usize>(
    depth: Real,
    width: Real,
    dp: Real,
    layers: usize,
    coefsound: Real,
    coefh: Real,
    start: HydrostaticStart,
) -> (Particles<D>, Parameters, Vector<D>, Vector<D>) {
    let mut parameters = Parameters::new(dp);
    parameters.smoothing = SmoothingLength::Coefh(coefh);
    let kernel = WendlandC2::<D>::new(parameters.smoothing_length::<D>().unwrap()).unwrap();
    let lattice = Lattice::new(dp)
        .unwrap()
        .with_start(start)
        .with_kernel(&kernel);
    parameters.sound_speed = SoundSpeed::Coefsound {
        coefsound,
        depth: Some(depth),
    };
    let c0 = parameters.reference_sound_speed(depth).unwrap();
    let eos = Tait::new(parameters.rho0, c0).unwrap();
    let g = parameters.gravity;
    let mut top = Vector::<D>::from_element(width);
    top[D - 1] = depth;
    let mut particles = lattice
        .fluid_block(Vector::<D>::zeros(), top, depth, g, &eos, FLUID)
        .unwrap();
    let mut tank_top = top;
    tank_top[D - 1] = 1.3 * depth;
    let mut walls = lattice.tank_walls(
        Vector::<D>::zeros(),
        tank_top,
        layers,
        TankFaces::open_top(),
        eos.reference_density(),
        WALLS,
    );
    lattice.set_hydrostatic(&mut walls, &eos, g, depth).unwrap();
    particles.append(&walls);
    let margin = (layers as Real + 2.0) * dp;
    let lo = Vector::<D>::from_element(-margin);
    let mut hi = Vector::<D>::from_element(width + margin);
    hi[D - 1] = 1.5 * depth;
    (particles, parameters, lo, hi)
}

/// The Shepard-normalised SPH interpolation of the fluid pressure at `x`:
/// sum_j P_j W_j V_j / sum_j W_j V_j over fluid particles, V_j = m_j / rho_j.
pub fn fluid_pressure_at<const D: usize, K: sphwave_kernels::Kernel<D>>(
    p: &Particles<D>,
    kernel: &K,
    x: &Vector<D>,
) -> Real {
    let (mut num, mut den) = (0.0, 0.0);
    for j in 0..p.len() {
        if p.kind[j] != sphwave_core::ParticleKind::Fluid {
            continue;
        }
        let w = kernel.value((x - p.position[j]).norm()) * p.mass[j] / p.density[j];
        num += w * p.pressure[j];
        den += w;
    }
    num / den
}

/// A dam break: a water column `width` x `height` at the left of a tank `length` long,
/// for tests that need the particles to move.
pub fn dam_break(
    dp: Real,
    width: Real,
    height: Real,
    length: Real,
) -> (Particles<2>, Parameters, Vector<2>, Vector<2>) {
    let lattice = Lattice::new(dp).unwrap();
    let parameters = Parameters::new(dp);
    let c0 = parameters.reference_sound_speed(height).unwrap();
    let eos = Tait::new(parameters.rho0, c0).unwrap();
    let g = parameters.gravity;
    let mut particles = lattice
        .fluid_block(
            Vector::<2>::zeros(),
            Vector::<2>::new(width, height),
            height,
            g,
            &eos,
            FLUID,
        )
        .unwrap();
    let walls = lattice.tank_walls(
        Vector::<2>::zeros(),
        Vector::<2>::new(length, 1.5 * height),
        2,
        TankFaces::open_top(),
        eos.reference_density(),
        WALLS,
    );
    particles.append(&walls);
    (
        particles,
        parameters,
        Vector::<2>::new(-0.1, -0.1),
        Vector::<2>::new(length + 0.1, 3.0 * height),
    )
}

/// The largest fluid-particle speed (m/s).
pub fn max_fluid_speed<const D: usize>(p: &Particles<D>) -> Real {
    (0..p.len())
        .filter(|&i| p.kind[i] == sphwave_core::ParticleKind::Fluid)
        .map(|i| p.velocity[i].norm())
        .fold(0.0, Real::max)
}

/// The height of the highest fluid particle (m).
pub fn top_fluid_height<const D: usize>(p: &Particles<D>) -> Real {
    (0..p.len())
        .filter(|&i| p.kind[i] == sphwave_core::ParticleKind::Fluid)
        .map(|i| p.position[i][D - 1])
        .fold(Real::NEG_INFINITY, Real::max)
}

/// Every particle's position, velocity, density, pressure and id as bits, in order: two
/// states compare bit for bit through it.
pub fn bits(p: &Particles<2>) -> Vec<u64> {
    let mut out = Vec::new();
    for i in 0..p.len() {
        out.extend(
            p.position[i]
                .iter()
                .chain(p.velocity[i].iter())
                .map(|c| c.to_bits()),
        );
        out.extend([
            p.density[i].to_bits(),
            p.pressure[i].to_bits(),
            p.id[i] as u64,
        ]);
    }
    out
}

/// The simulation of the builder's default models in 2D (the rank tests').
pub type Sim = sphwave::Simulation<
    2,
    sphwave::kernels::WendlandC2<2>,
    sphwave::fluid::Tait,
    sphwave::fluid::MonaghanArtificial,
    sphwave::fluid::Fourtakas2019,
    sphwave::integrators::Symplectic,
>;

/// Steps `sim` until it has taken `steps` steps in all; the dt bits of those taken.
pub fn step_to(sim: &mut Sim, steps: u64) -> Vec<u64> {
    let mut dts = Vec::new();
    while sim.state().step < steps {
        dts.push(sim.step().unwrap().dt.to_bits());
    }
    dts
}

/// `body(sim)` on every one of `size` ranks (threads of one process; 1: one process,
/// no communicator), each simulation from `builder`; rank 0's result.
pub fn on_ranks<T: Send>(
    size: usize,
    builder: impl Fn() -> sphwave::SimulationBuilder<2> + Sync,
    body: impl Fn(Sim) -> T + Sync,
) -> T {
    use sphwave::communicators::{Communicator, InProcessRanks};
    if size == 1 {
        return body(builder().build().unwrap());
    }
    std::thread::scope(|s| {
        let (builder, body) = (&builder, &body);
        let handles: Vec<_> = InProcessRanks::new(size)
            .into_iter()
            .map(|comm| {
                s.spawn(move || {
                    let comm: std::sync::Arc<dyn Communicator> = std::sync::Arc::new(comm);
                    body(builder().communicator(comm).build().unwrap())
                })
            })
            .collect();
        let mut results: Vec<T> = handles.into_iter().map(|h| h.join().unwrap()).collect();
        results.swap_remove(0)
    })
}
