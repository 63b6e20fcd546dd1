//! Periodic grids against the O(N^2) reference over all images, and the half lists'
//! rule: each pair (and each image of it) stored once, in a row that writes only to its
//! own slab or the next one.

use proptest::prelude::*;
use sphwave_core::{Real, Vector, Vector2, Vector3};
use sphwave_neighbours::{CellGrid, NeighbourList, brute_force};

/// A grid over `0 .. periods` with the given axes periodic, built on `points`.
fn periodic_grid<const D: usize>(
    points: &[Vector<D>],
    periods: Vector<D>,
    periodic: [bool; D],
    radius: Real,
    skin: Real,
) -> CellGrid<D> {
    let mut grid = CellGrid::<D>::with_skin(Vector::zeros(), periods, radius, skin)
        .unwrap()
        .with_periodic_axes(periodic)
        .unwrap();
    grid.build(points, None).unwrap();
    grid
}

/// The whole number of periods between `x_k - x_j` and a reported separation `r`.
fn periods_between<const D: usize>(
    grid: &CellGrid<D>,
    xk: &Vector<D>,
    xj: &Vector<D>,
    r: &Vector<D>,
) -> [i8; D] {
    let extent = grid.max() - grid.min();
    std::array::from_fn(|a| ((xk[a] - xj[a] - r[a]) / extent[a]).round() as i8)
}

/// Every particle's neighbours (input index, image in periods) from the grid's visit.
fn grid_images<const D: usize>(
    grid: &CellGrid<D>,
    points: &[Vector<D>],
) -> Vec<Vec<(usize, [i8; D])>> {
    let order = grid.order();
    let mut out = vec![Vec::new(); points.len()];
    for k in 0..grid.len() {
        let i = order[k];
        let mut found = Vec::new();
        grid.for_each_neighbour(k, |j, r, r2| {
            assert_eq!(r2, r.norm_squared());
            let j = order[j];
            found.push((j, periods_between(grid, &points[i], &points[j], &r)));
        });
        found.sort_unstable();
        out[i] = found;
    }
    out
}

fn periods_of<const D: usize>(extent: Vector<D>, periodic: [bool; D]) -> [Option<Real>; D] {
    std::array::from_fn(|a| periodic[a].then_some(extent[a]))
}

fn cloud<const D: usize>(max_len: usize) -> impl Strategy<Value = Vec<[Real; 3]>> {
    prop::collection::vec(prop::array::uniform3(0.0..1.0), 1..max_len)
}

/// Points of the unit cloud `u` scaled to the box `0 .. extent` (upper faces excluded).
fn scaled<const D: usize>(u: &[[Real; 3]], extent: Vector<D>) -> Vec<Vector<D>> {
    u.iter()
        .map(|p| Vector::<D>::from_fn(|a, _| p[a] * extent[a]))
        .collect()
}

/// Every entry of a half list as an unordered pair (lower input index first) with the
/// image of the higher one, and the slab rule: row k reaches only its slab and the next
/// (cyclically where x is periodic), and across the x seam only from the last slab to
/// the first, one period up.
fn half_pairs<const D: usize>(
    grid: &CellGrid<D>,
    list: &NeighbourList,
) -> Vec<(usize, usize, [i8; D])> {
    let order = grid.order();
    let slabs = grid.slab_count();
    let slab_of = |k: usize| {
        (0..slabs)
            .find(|&s| grid.slab_particles(s).contains(&k))
            .unwrap()
    };
    let mut pairs = Vec::new();
    for k in 0..grid.len() {
        let codes = list.candidate_shifts(k);
        // Without periodic axes the list keeps no codes: every image is the particle.
        assert!(codes.len() == list.candidate_count(k) || codes.is_empty());
        let mut scratch = Vec::new();
        for (m, &j) in list.candidates(k, &mut scratch).iter().enumerate() {
            let j = j as usize;
            let code = codes
                .get(m)
                .copied()
                .unwrap_or(sphwave_neighbours::NO_SHIFT);
            let along_x = CellGrid::<D>::periods_along(code, 0);
            let (sk, sj) = (slab_of(k), slab_of(j));
            if along_x == 0 {
                assert!(j > k, "row {k} holds {j} (no x seam) below it");
                assert!(
                    sj == sk || sj == sk + 1,
                    "row {k} in slab {sk} reaches slab {sj}"
                );
            } else {
                assert_eq!(along_x, 1, "row {k} holds an image one period down along x");
                assert_eq!(
                    (sk, sj),
                    (slabs - 1, 0),
                    "x seam pair outside the end slabs"
                );
            }
            let n: [i8; D] = std::array::from_fn(|a| CellGrid::<D>::periods_along(code, a));
            let (i, jj) = (order[k], order[j]);
            // From i: x_i - (x_j + n L). From j the same image pair is (j, i, -n).
            pairs.push(if i < jj {
                (i, jj, n)
            } else {
                (jj, i, n.map(|m| -m))
            });
        }
    }
    pairs.sort_unstable();
    pairs
}

/// The brute-force pairs within `cutoff` over all images, each once (lower index first).
fn brute_pairs<const D: usize>(
    points: &[Vector<D>],
    cutoff: Real,
    periods: [Option<Real>; D],
) -> Vec<(usize, usize, [i8; D])> {
    let lists = brute_force::periodic_neighbour_lists(points, cutoff, periods);
    let mut pairs: Vec<(usize, usize, [i8; D])> = lists
        .iter()
        .enumerate()
        .flat_map(|(i, l)| {
            l.iter()
                .filter(move |(j, _)| *j > i)
                .map(move |&(j, n)| (i, j, n))
        })
        .collect();
    pairs.sort_unstable();
    pairs
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// 2D: any axes periodic, periods from one cell to many; the grid finds exactly the
    /// reference's images, and its half list stores each image pair once.
    #[test]
    fn periodic_2d_matches_brute_force(u in cloud::<2>(150),
                                       lx in 0.35f64..3.0, lz in 0.35f64..3.0,
                                       px in any::<bool>(), pz in any::<bool>(),
                                       radius in 0.1f64..0.3, skin_rel in 0.0f64..0.15) {
        let skin = skin_rel * radius;
        let extent = Vector2::new(lx, lz);
        let periodic = [px, pz];
        let points = scaled(&u, extent);
        let grid = periodic_grid(&points, extent, periodic, radius, skin);
        prop_assert_eq!(grid_images(&grid, &points),
            brute_force::periodic_neighbour_lists(&points, radius, periods_of(extent, periodic)));
        let mut list = NeighbourList::new();
        list.rebuild_half_with(&grid, |_, _| true);
        prop_assert_eq!(list.has_shifts(), px || pz);
        prop_assert_eq!(half_pairs(&grid, &list),
            brute_pairs(&points, radius + skin, periods_of(extent, periodic)));
    }

    /// 3D, as in 2D: a narrow periodic y (one or two cells across, where a pair is
    /// within reach through two images) and any other axes periodic.
    #[test]
    fn periodic_3d_matches_brute_force(u in cloud::<3>(150),
                                       lx in 0.35f64..2.0, ly in 0.3f64..0.7, lz in 0.35f64..2.0,
                                       px in any::<bool>(), pz in any::<bool>(),
                                       radius in 0.1f64..0.25, skin_rel in 0.0f64..0.15) {
        let skin = skin_rel * radius;
        let extent = Vector3::new(lx, ly, lz);
        let periodic = [px, true, pz];
        let points = scaled(&u, extent);
        let grid = periodic_grid(&points, extent, periodic, radius, skin);
        prop_assert_eq!(grid_images(&grid, &points),
            brute_force::periodic_neighbour_lists(&points, radius, periods_of(extent, periodic)));
        let mut list = NeighbourList::new();
        list.rebuild_half_with(&grid, |_, _| true);
        prop_assert_eq!(half_pairs(&grid, &list),
            brute_pairs(&points, radius + skin, periods_of(extent, periodic)));
    }
}

#[test]
fn a_periodic_x_axis_has_an_even_number_of_slabs_or_one() {
    let grid = |lx: Real| {
        CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(lx, 1.0), 0.1, 0.0)
            .unwrap()
            .with_periodic_axes([true, false])
    };
    // 7 cells fit in 0.75: 6 slabs of 0.125, each at least the cell side 0.1.
    let seven = grid(0.75).unwrap();
    assert_eq!(seven.slab_count(), 6);
    assert_eq!(grid(0.15).unwrap().slab_count(), 1);
    assert_eq!(grid(0.25).unwrap().slab_count(), 2);
    // Shorter than one cell: refused, naming the period.
    let err = grid(0.05).unwrap_err();
    assert!(err.to_string().contains("period"), "{err}");
    // Along z any whole number of cells.
    let z = CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(1.0, 0.75), 0.1, 0.0)
        .unwrap()
        .with_periodic_axes([false, true])
        .unwrap();
    assert_eq!(z.dims(), [10, 7]);
}

#[test]
fn wrapping_brings_positions_into_the_period_and_leaves_the_rest() {
    let grid = CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(2.0, 1.0), 0.1, 0.01)
        .unwrap()
        .with_periodic_axes([true, false])
        .unwrap();
    let mut x = vec![
        Vector2::new(-0.25, 0.5),
        Vector2::new(2.0, 0.5),
        Vector2::new(2.3, -0.5),
        Vector2::new(0.7, 3.0),
        Vector2::new(Real::NAN, 0.5),
    ];
    grid.wrap(&mut x);
    assert_eq!(x[0], Vector2::new(1.75, 0.5));
    assert_eq!(x[1], Vector2::new(0.0, 0.5));
    assert!((x[2].x - 0.3).abs() < 1e-12 && x[2].y == -0.5);
    // In the period already: the same bits; z is not periodic.
    assert_eq!(x[3], Vector2::new(0.7, 3.0));
    assert!(x[4].x.is_nan());
}
