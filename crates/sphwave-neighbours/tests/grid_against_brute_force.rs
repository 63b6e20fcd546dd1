//! The cell grid against the O(N^2) reference.

use proptest::prelude::*;
use sphwave_core::{Error, Real, Vector, Vector2};
use sphwave_neighbours::{CellGrid, brute_force};

fn grid_lists<const D: usize>(
    positions: &[Vector<D>],
    lo: Real,
    hi: Real,
    radius: Real,
) -> Vec<Vec<usize>> {
    let mut grid =
        CellGrid::<D>::new(Vector::from_element(lo), Vector::from_element(hi), radius).unwrap();
    grid.build(positions, None).unwrap();
    check_sorted_by_cell(&grid);
    grid.neighbour_lists()
}

/// The sorted particles are grouped by cell, in increasing cell order, and each cell's
/// range holds exactly its particles.
fn check_sorted_by_cell<const D: usize>(grid: &CellGrid<D>) {
    let mut total = 0;
    for c in 0..grid.cell_count() {
        let range = grid.cell_particles(c);
        total += range.len();
        for k in range {
            assert_eq!(grid.cell_of(k), c);
            assert_eq!(grid.cell_index(&grid.sorted_positions()[k]), Some(c));
        }
    }
    assert_eq!(total, grid.len());
    for (k, &i) in grid.order().iter().enumerate() {
        assert_eq!(grid.sorted_index_of(i), k);
    }
}

fn cloud<const D: usize>(
    max_len: usize,
    lo: Real,
    hi: Real,
) -> impl Strategy<Value = Vec<Vector<D>>> {
    prop::collection::vec(prop::array::uniform3(lo..=hi), 0..max_len).prop_map(|v| {
        v.into_iter()
            .map(|a| Vector::<D>::from_fn(|k, _| a[k]))
            .collect()
    })
}

/// Points snapped to a lattice of spacing `radius / 2`, so that many sit exactly on cell
/// faces, edges and corners, and many pairs are exactly one radius apart.
fn snapped<const D: usize>(max_len: usize, cells: u32) -> impl Strategy<Value = Vec<Vector<D>>> {
    prop::collection::vec(prop::array::uniform3(0..=2 * cells), 1..max_len).prop_map(|v| {
        v.into_iter()
            .map(|a| Vector::<D>::from_fn(|k, _| a[k] as Real * 0.5))
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn random_cloud_2d(points in cloud::<2>(300, -1.0, 2.0), radius in 0.05f64..1.5) {
        prop_assert_eq!(grid_lists(&points, -1.0, 2.0, radius), brute_force::neighbour_lists(&points, radius));
    }

    #[test]
    fn random_cloud_3d(points in cloud::<3>(300, -1.0, 2.0), radius in 0.05f64..1.5) {
        prop_assert_eq!(grid_lists(&points, -1.0, 2.0, radius), brute_force::neighbour_lists(&points, radius));
    }

    #[test]
    fn points_on_faces_and_corners_2d(points in snapped::<2>(200, 6)) {
        prop_assert_eq!(grid_lists(&points, 0.0, 6.0, 1.0), brute_force::neighbour_lists(&points, 1.0));
    }

    #[test]
    fn points_on_faces_and_corners_3d(points in snapped::<3>(200, 4)) {
        prop_assert_eq!(grid_lists(&points, 0.0, 4.0, 1.0), brute_force::neighbour_lists(&points, 1.0));
    }

    #[test]
    fn sparse_cloud_with_empty_cells(points in cloud::<2>(12, 0.0, 50.0)) {
        prop_assert_eq!(grid_lists(&points, 0.0, 50.0, 4.0), brute_force::neighbour_lists(&points, 4.0));
    }

    #[test]
    fn all_particles_in_one_cell(points in cloud::<3>(100, 0.0, 0.999)) {
        let lists = grid_lists(&points, 0.0, 5.0, 1.0);
        prop_assert_eq!(&lists, &brute_force::neighbour_lists(&points, 1.0));
        // Every particle sits in cell 0.
        let mut grid = CellGrid::<3>::new(Vector::zeros(), Vector::from_element(5.0), 1.0).unwrap();
        grid.build(&points, None).unwrap();
        prop_assert_eq!(grid.cell_particles(0).len(), points.len());
    }
}

#[test]
fn single_particle_has_no_neighbours() {
    let points = [Vector2::new(0.5, 0.5)];
    assert_eq!(
        grid_lists(&points, 0.0, 1.0, 0.3),
        vec![Vec::<usize>::new()]
    );
}

#[test]
fn no_particles_is_fine() {
    let points: [Vector<2>; 0] = [];
    assert!(grid_lists(&points, 0.0, 1.0, 0.3).is_empty());
}

#[test]
fn particle_outside_the_grid_is_a_clear_error() {
    let mut grid = CellGrid::<2>::new(Vector::zeros(), Vector2::new(1.0, 1.0), 0.1).unwrap();
    let points = [
        Vector2::new(0.5, 0.5),
        Vector2::new(1.2, 0.5),
        Vector2::new(-3.0, 0.0),
    ];
    let err = grid.build(&points, Some(&[7, 8, 9])).unwrap_err();
    match &err {
        Error::ParticleOutsideDomain { id, position, .. } => {
            assert_eq!(*id, 8);
            assert_eq!(position, &vec![1.2, 0.5]);
        }
        other => panic!("unexpected error {other:?}"),
    }
    assert!(err.to_string().contains("particle 8"), "{err}");
    assert!(grid.is_empty());

    let nan = [Vector2::new(Real::NAN, 0.5)];
    assert!(matches!(
        grid.build(&nan, None),
        Err(Error::NonFinite { id: 0, .. })
    ));
    // The grid stays usable.
    grid.build(&points[..1], None).unwrap();
    assert_eq!(grid.len(), 1);
}

#[test]
fn upper_faces_belong_to_the_grid() {
    let points = [
        Vector2::new(1.0, 1.0),
        Vector2::new(0.95, 1.0),
        Vector2::new(0.0, 0.0),
    ];
    assert_eq!(
        grid_lists(&points, 0.0, 1.0, 0.1),
        brute_force::neighbour_lists(&points, 0.1)
    );
}

#[test]
fn bad_grids_are_refused() {
    assert!(CellGrid::<2>::new(Vector::zeros(), Vector2::new(1.0, 1.0), 0.0).is_err());
    assert!(CellGrid::<2>::new(Vector::zeros(), Vector2::new(1.0, -1.0), 0.1).is_err());
    assert!(CellGrid::<2>::new(Vector::zeros(), Vector2::new(Real::NAN, 1.0), 0.1).is_err());
    assert!(matches!(
        CellGrid::<3>::new(Vector::zeros(), Vector::from_element(1e6), 1e-3),
        Err(Error::TooManyCells { .. })
    ));
}

/// The grid's sorted positions, each moved in the direction of `moves[k]` by less than
/// half the skin (0.499 skin times the move's length, capped at one).
fn moved_within_half_skin(grid: &CellGrid<2>, moves: &[[Real; 2]], skin: Real) -> Vec<Vector2> {
    grid.sorted_positions()
        .iter()
        .zip(moves)
        .map(|(x, m)| {
            let d = Vector2::new(m[0], m[1]);
            let n = d.norm().max(1e-300);
            x + d / n * (0.499 * skin * n.min(1.0))
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Particles moved by up to skin / 2 after the build: the grid stays valid and still
    /// finds exactly the brute-force neighbours at the new positions.
    #[test]
    fn skin_keeps_the_grid_exact(points in cloud::<2>(200, 0.0, 3.0),
                                 moves in prop::collection::vec(prop::array::uniform2(-1.0f64..1.0), 200),
                                 radius in 0.1f64..0.8, skin_rel in 0.0f64..0.5) {
        let skin = skin_rel * radius;
        let mut grid = CellGrid::<2>::with_skin(Vector2::from_element(-1.0), Vector2::from_element(4.0), radius, skin).unwrap();
        grid.build(&points, None).unwrap();
        let moved = moved_within_half_skin(&grid, &moves, skin);
        prop_assert!(grid.is_valid_for(&moved));
        let mut lists: Vec<Vec<usize>> = vec![Vec::new(); moved.len()];
        for (k, list) in lists.iter_mut().enumerate() {
            grid.for_each_neighbour_at(k, &moved, |j, _, _| list.push(j));
            list.sort_unstable();
        }
        prop_assert_eq!(lists, brute_force::neighbour_lists(&moved, radius));
    }
}

#[test]
fn moving_past_half_the_skin_invalidates_the_grid() {
    let points = [Vector2::new(1.0, 1.0), Vector2::new(2.0, 2.0)];
    let mut grid =
        CellGrid::<2>::with_skin(Vector2::zeros(), Vector2::new(3.0, 3.0), 0.5, 0.2).unwrap();
    grid.build(&points, None).unwrap();
    assert!(grid.is_valid_for(grid.sorted_positions()));
    let far = [Vector2::new(1.11, 1.0), Vector2::new(2.0, 2.0)];
    assert!(!grid.is_valid_for(&far));
    let nan = [Vector2::new(Real::NAN, 1.0), Vector2::new(2.0, 2.0)];
    assert!(!grid.is_valid_for(&nan));
    assert!(!grid.is_valid_for(&points[..1]));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The Verlet lists find exactly the brute-force neighbours after moves of up to half
    /// the skin, in the same order as the grid's own visit.
    #[test]
    fn neighbour_lists_match_the_grid_and_brute_force(points in cloud::<2>(200, 0.0, 3.0),
                                 moves in prop::collection::vec(prop::array::uniform2(-1.0f64..1.0), 200),
                                 radius in 0.1f64..0.8, skin_rel in 0.0f64..0.5) {
        let skin = skin_rel * radius;
        let mut grid = CellGrid::<2>::with_skin(Vector2::from_element(-1.0), Vector2::from_element(4.0), radius, skin).unwrap();
        grid.build(&points, None).unwrap();
        let mut list = sphwave_neighbours::NeighbourList::new();
        list.rebuild(&grid);
        let moved = moved_within_half_skin(&grid, &moves, skin);
        for k in 0..moved.len() {
            let (mut a, mut b) = (Vec::new(), Vec::new());
            list.for_each_neighbour_at(k, &moved, &grid, |j, _, _| a.push(j));
            grid.for_each_neighbour_at(k, &moved, |j, _, _| b.push(j));
            prop_assert_eq!(&a, &b);
        }
        let mut lists: Vec<Vec<usize>> = vec![Vec::new(); moved.len()];
        for (k, l) in lists.iter_mut().enumerate() {
            list.for_each_neighbour_at(k, &moved, &grid, |j, _, _| l.push(j));
            l.sort_unstable();
        }
        prop_assert_eq!(lists, brute_force::neighbour_lists(&moved, radius));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// One list rebuilt over clouds of different density (its rows outgrowing their
    /// capacity, then holding fewer) matches a fresh list every time.
    #[test]
    fn a_reused_list_matches_a_fresh_one(clouds in prop::collection::vec(cloud::<2>(200, 0.0, 3.0), 1..5),
                                         scales in prop::collection::vec(0.2f64..1.0, 5)) {
        let mut reused = sphwave_neighbours::NeighbourList::new();
        for (points, scale) in clouds.iter().zip(&scales) {
            // Shrinking the cloud towards the origin packs more neighbours into a row.
            let points: Vec<Vector2> = points.iter().map(|p| p * *scale).collect();
            let mut grid = CellGrid::<2>::with_skin(Vector2::from_element(-1.0), Vector2::from_element(4.0), 0.3, 0.05).unwrap();
            grid.build(&points, None).unwrap();
            reused.rebuild_half_with(&grid, |_, _| true);
            let mut fresh = sphwave_neighbours::NeighbourList::new();
            fresh.rebuild_half_with(&grid, |_, _| true);
            // Compact: 4 bytes a particle and 2 an entry (a half list's entries lie
            // within 2 bytes of their block here), an eighth spare at most (and each
            // block's few spare entries and bookkeeping).
            let tight = (4 * points.len() + 2 * reused.pairs()) * 9 / 8 + 64 * 16 + 4096;
            prop_assert!(reused.heap_bytes() <= tight, "{} bytes > {tight}", reused.heap_bytes());
            let (mut a, mut b) = (Vec::new(), Vec::new());
            for k in 0..points.len() {
                prop_assert_eq!(reused.candidates(k, &mut a), fresh.candidates(k, &mut b));
            }
        }
    }
}

#[test]
fn filtered_lists_keep_only_the_chosen_pairs() {
    let points: Vec<Vector2> = (0..400)
        .map(|k| Vector2::new((k % 20) as Real * 0.1, (k / 20) as Real * 0.1))
        .collect();
    let mut grid = CellGrid::<2>::with_skin(
        Vector2::from_element(-1.0),
        Vector2::from_element(3.0),
        0.25,
        0.05,
    )
    .unwrap();
    grid.build(&points, None).unwrap();
    let (mut all, mut even) = (
        sphwave_neighbours::NeighbourList::new(),
        sphwave_neighbours::NeighbourList::new(),
    );
    all.rebuild(&grid);
    even.rebuild_with(&grid, |k, j| (k + j).is_multiple_of(2));
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for k in 0..points.len() {
        let want: Vec<u32> = all
            .candidates(k, &mut a)
            .iter()
            .copied()
            .filter(|&j| (k + j as usize).is_multiple_of(2))
            .collect();
        assert_eq!(even.candidates(k, &mut b), &want[..]);
    }
    assert!(even.pairs() < all.pairs());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A half list holds each pair of the full list once, in the row of its lower
    /// sorted index, and every entry of a row lies in the row's slab or the next one
    /// (the property the solver's parallel slab sweep relies on); the slabs partition
    /// the sorted particles in order.
    #[test]
    fn half_lists_hold_each_pair_once_within_two_slabs(points in cloud::<2>(300, 0.0, 3.0),
                                                       radius in 0.1f64..0.8, skin_rel in 0.0f64..0.5) {
        let mut grid = CellGrid::<2>::with_skin(Vector2::from_element(-1.0), Vector2::from_element(4.0), radius, skin_rel * radius).unwrap();
        grid.build(&points, None).unwrap();
        let (mut full, mut half) = (sphwave_neighbours::NeighbourList::new(), sphwave_neighbours::NeighbourList::new());
        full.rebuild(&grid);
        half.rebuild_half_with(&grid, |_, _| true);
        prop_assert!(half.is_half() && !full.is_half());
        prop_assert_eq!(2 * half.pairs(), full.pairs());
        let mut slab_of = vec![usize::MAX; points.len()];
        let mut next = 0;
        for s in 0..grid.slab_count() {
            let range = grid.slab_particles(s);
            prop_assert_eq!(range.start, next);
            next = range.end;
            for k in range {
                slab_of[k] = s;
            }
        }
        prop_assert_eq!(next, points.len());
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for k in 0..points.len() {
            let want: Vec<u32> = full.candidates(k, &mut a).iter().copied().filter(|&j| j as usize > k).collect();
            prop_assert_eq!(half.candidates(k, &mut b), &want[..]);
            for &j in half.candidates(k, &mut b) {
                let (a, b) = (slab_of[k], slab_of[j as usize]);
                prop_assert!(b == a || b == a + 1, "pair ({}, {}) spans slabs {} and {}", k, j, a, b);
            }
        }
    }
}
