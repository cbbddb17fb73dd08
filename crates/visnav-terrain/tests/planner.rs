//! Planner tests against analytic geometry: every check is made against the true hazard
//! discs, not the grid, so the grid's conservatism is tested too.
#![allow(
    clippy::unwrap_used,
    reason = "test helpers and proptest bodies outside #[test] functions"
)]

use nalgebra::{Point3, Vector2};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use std::f64::consts::PI;
use visnav_terrain::{
    ElevationMap, GridSpec, PlannedPath, PlannerConfig, TerrainError, TraversabilityConfig,
    TraversabilityMap, plan,
};

fn v(x: f64, y: f64) -> Vector2<f64> {
    Vector2::new(x, y)
}

/// The smallest distance from the path (sampled every 5 mm) to the discs' edges.
fn min_true_clearance(path: &PlannedPath, discs: &[(Vector2<f64>, f64)]) -> f64 {
    let mut min = f64::INFINITY;
    for w in path.waypoints.windows(2) {
        let n = ((w[1] - w[0]).norm() / 0.005).ceil().max(1.0) as usize;
        for k in 0..=n {
            let p = w[0] + (w[1] - w[0]) * (k as f64 / n as f64);
            for &(c, r) in discs {
                min = min.min((p - c).norm() - r);
            }
        }
    }
    min
}

/// Shortest path length from `a` to `b` around one disc (centre `c`, radius `rho`): the
/// straight segment if it misses the disc, else two tangent segments and the arc between them.
fn around_disc(a: Vector2<f64>, b: Vector2<f64>, c: Vector2<f64>, rho: f64) -> f64 {
    let ab = b - a;
    let t = ((c - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    if (a + ab * t - c).norm() >= rho {
        return ab.norm();
    }
    let (da, db) = ((a - c).norm(), (b - c).norm());
    let angle = ((a - c).dot(&(b - c)) / (da * db)).clamp(-1.0, 1.0).acos();
    let arc = angle - (rho / da).acos() - (rho / db).acos();
    (da * da - rho * rho).sqrt() + (db * db - rho * rho).sqrt() + rho * arc
}

fn free_map(min: Vector2<f64>, max: Vector2<f64>, cell_m: f64) -> TraversabilityMap {
    TraversabilityMap::all_free(GridSpec::covering(min, max, cell_m).unwrap()).unwrap()
}

#[test]
fn unobstructed_plan_is_the_straight_segment() {
    let mut map = free_map(v(0.0, 0.0), v(10.0, 10.0), 0.05);
    map.add_hazard_disc(v(9.0, 1.0), 0.3).unwrap(); // far off the line
    map.inflate(0.3).unwrap();
    let (start, goal) = (v(1.03, 2.21), v(8.77, 7.49));
    let path = plan(&map, start, goal, &PlannerConfig::default()).unwrap();
    assert_eq!(path.waypoints, vec![start, goal]);
    assert!((path.length_m - (goal - start).norm()).abs() < 1e-12);
    assert!(path.min_clearance_m >= 0.3);
}

#[test]
fn length_around_a_disc_is_near_the_analytic_shortest_path() {
    let (centre, radius, rover) = (v(5.0, 0.0), 1.0, 0.3);
    let mut map = free_map(v(0.0, -3.0), v(10.0, 3.0), 0.05);
    map.add_hazard_disc(centre, radius).unwrap();
    map.inflate(rover).unwrap();
    for (start, goal) in [
        (v(1.0, 0.0), v(9.0, 0.0)),
        (v(1.0, 0.4), v(9.0, -0.2)),
        (v(0.5, -1.0), v(8.0, 0.9)),
    ] {
        let path = plan(&map, start, goal, &PlannerConfig::shortest()).unwrap();
        let analytic = around_disc(start, goal, centre, radius + rover);
        let ratio = path.length_m / analytic;
        let clearance = min_true_clearance(&path, &[(centre, radius)]);
        println!(
            "disc: {start:?} -> {goal:?}: {} waypoints, {:.4} m vs analytic {:.4} m (ratio {:.4}), \
             true clearance {:.4} m, expanded {}",
            path.waypoints.len(),
            path.length_m,
            analytic,
            ratio,
            clearance,
            path.expanded
        );
        assert!(clearance >= rover, "{clearance}");
        // A safe path cannot be shorter than the analytic one (up to the 5 mm sampling).
        assert!(ratio > 0.999, "{ratio}");
        assert!(ratio < 1.03, "{ratio}");
        assert!(path.waypoints.len() <= 8, "{:?}", path.waypoints);
    }
}

#[test]
fn clearance_cost_widens_the_berth() {
    let (centre, radius, rover) = (v(5.0, 0.0), 1.0, 0.3);
    let mut map = free_map(v(0.0, -3.0), v(10.0, 3.0), 0.05);
    map.add_hazard_disc(centre, radius).unwrap();
    map.inflate(rover).unwrap();
    let (start, goal) = (v(1.0, 0.2), v(9.0, 0.2));
    let shortest = plan(&map, start, goal, &PlannerConfig::shortest()).unwrap();
    let wide = plan(&map, start, goal, &PlannerConfig::new(2.0, 0.4).unwrap()).unwrap();
    let (c0, c1) = (
        min_true_clearance(&shortest, &[(centre, radius)]),
        min_true_clearance(&wide, &[(centre, radius)]),
    );
    println!(
        "clearance cost: shortest {:.3} m / clearance {c0:.3} m; weighted {:.3} m / {c1:.3} m",
        shortest.length_m, wide.length_m
    );
    assert!(c1 > c0 + 0.05, "{c0} {c1}");
    assert!(wide.length_m < 1.05 * shortest.length_m);
    assert!(wide.length_m >= shortest.length_m);
}

#[test]
fn walled_off_goal_has_no_path() {
    let mut map = free_map(v(0.0, 0.0), v(10.0, 6.0), 0.05);
    // A row of touching discs across the whole map at x = 5.
    let wall: Vec<_> = (0..=30).map(|k| (v(5.0, 0.2 * k as f64), 0.15)).collect();
    map.add_hazard_discs(&wall).unwrap();
    map.inflate(0.2).unwrap();
    let r = plan(&map, v(1.0, 3.0), v(9.0, 3.0), &PlannerConfig::default());
    assert!(matches!(r, Err(TerrainError::NoPath { .. })), "{r:?}");
    // A ring around the goal, too.
    let mut map = free_map(v(0.0, 0.0), v(10.0, 10.0), 0.05);
    let ring: Vec<_> = (0..40)
        .map(|k| {
            let a = 2.0 * PI * k as f64 / 40.0;
            (v(7.0 + 1.5 * a.cos(), 7.0 + 1.5 * a.sin()), 0.15)
        })
        .collect();
    map.add_hazard_discs(&ring).unwrap();
    map.inflate(0.2).unwrap();
    let r = plan(&map, v(1.0, 1.0), v(7.0, 7.0), &PlannerConfig::default());
    assert!(matches!(r, Err(TerrainError::NoPath { .. })), "{r:?}");
    // With a gap of about 1.1 m (five discs removed), a path exists.
    let gapped: Vec<_> = ring
        .iter()
        .enumerate()
        .filter(|(k, _)| !(3..=7).contains(k))
        .map(|(_, d)| *d)
        .collect();
    let mut map = free_map(v(0.0, 0.0), v(10.0, 10.0), 0.05);
    map.add_hazard_discs(&gapped).unwrap();
    map.inflate(0.2).unwrap();
    let path = plan(&map, v(1.0, 1.0), v(7.0, 7.0), &PlannerConfig::default()).unwrap();
    assert!(min_true_clearance(&path, &gapped) >= 0.2);
}

/// An L-shaped corridor cut into a 0.5 m high plateau, mapped from points: elevation ->
/// traversability -> plan.
#[test]
fn corridor_is_followed() {
    let spec = GridSpec::new(v(0.0, 0.0), 0.05, 200, 200).unwrap();
    let half_width = 0.6;
    // Corridor: y in [1 - w, 1 + w] for x in [0.4, 8 + w]; x in [8 - w, 8 + w] for y up to 9.4.
    let in_corridor = |x: f64, y: f64| {
        ((0.4..8.0 + half_width).contains(&x) && (y - 1.0).abs() <= half_width)
            || ((x - 8.0).abs() <= half_width && (1.0 - half_width..9.4).contains(&y))
    };
    let mut points = Vec::new();
    for i in 0..400 {
        for j in 0..400 {
            let (x, y) = ((i as f64 + 0.5) * 0.025, (j as f64 + 0.5) * 0.025);
            let z = if in_corridor(x, y) { 0.0 } else { 0.5 };
            points.push(Point3::new(x, y, z));
        }
    }
    let elevation = ElevationMap::from_points(spec, &points).unwrap();
    let mut map =
        TraversabilityMap::from_elevation(&elevation, &TraversabilityConfig::default()).unwrap();
    let rover = 0.2;
    map.inflate(rover).unwrap();
    let (start, goal) = (v(1.0, 1.0), v(8.0, 9.0));
    let path = plan(&map, start, goal, &PlannerConfig::default()).unwrap();
    println!(
        "corridor: {} waypoints {:?}, {:.3} m, min clearance {:.3} m",
        path.waypoints.len(),
        path.waypoints,
        path.length_m,
        path.min_clearance_m
    );
    // Every point of the path keeps the rover inside the corridor (sampled every 5 mm, the
    // rover disc tested at 16 points on its rim).
    for w in path.waypoints.windows(2) {
        let n = ((w[1] - w[0]).norm() / 0.005).ceil() as usize;
        for k in 0..=n {
            let p = w[0] + (w[1] - w[0]) * (k as f64 / n as f64);
            for a in 0..16 {
                let t = 2.0 * PI * a as f64 / 16.0;
                let q = p + v(t.cos(), t.sin()) * rover;
                assert!(in_corridor(q.x, q.y), "rover leaves the corridor at {p:?}");
            }
        }
    }
    // Around the inner corner: the centreline is 7 + 8 m; the tightest the rover can take the
    // corner is about 13.4 m. The default clearance cost keeps it near the centreline.
    assert!(
        path.length_m > 13.0 && path.length_m < 15.0,
        "{}",
        path.length_m
    );
    assert!(path.waypoints.len() <= 6, "{:?}", path.waypoints);
}

fn disc_field() -> impl Strategy<Value = Vec<(Vector2<f64>, f64)>> {
    prop::collection::vec(((1.0..9.0f64), (0.0..10.0f64), (0.1..0.8f64)), 3..14).prop_map(|v| {
        v.into_iter()
            .map(|(x, y, r)| (Vector2::new(x, y), r))
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 48,
        rng_seed: RngSeed::Fixed(20260501),
        ..ProptestConfig::default()
    })]

    /// Random disc fields: every path returned keeps the rover clear of every disc along its
    /// whole length, and is no longer than 1.2x the path that a grid of half the cell size
    /// finds (the coarse grid is more conservative, so it may go round the other side of a gap
    /// the fine grid squeezes through; 1.2x bounds that).
    #[test]
    fn random_fields_give_collision_free_paths(
        discs in disc_field(),
        sy in 0.5..9.5f64,
        gy in 0.5..9.5f64,
    ) {
        let rover = 0.25;
        let (start, goal) = (v(0.4, sy), v(9.6, gy));
        let build = |cell_m: f64| {
            let mut map = free_map(v(0.0, 0.0), v(10.0, 10.0), cell_m);
            map.add_hazard_discs(&discs).unwrap();
            map.inflate(rover).unwrap();
            map
        };
        let coarse = plan(&build(0.1), start, goal, &PlannerConfig::shortest());
        let path = match coarse {
            Ok(p) => p,
            Err(TerrainError::StartInHazard { .. } | TerrainError::GoalInHazard { .. }
                | TerrainError::NoPath { .. }) => return Ok(()),
            Err(e) => panic!("{e}"),
        };
        let clearance = min_true_clearance(&path, &discs);
        prop_assert!(clearance >= rover, "true clearance {}", clearance);
        prop_assert!(path.min_clearance_m >= rover);
        prop_assert!(path.length_m >= (goal - start).norm() - 1e-9);
        if let Ok(fine) = plan(&build(0.05), start, goal, &PlannerConfig::shortest()) {
            prop_assert!(path.length_m <= 1.2 * fine.length_m,
                "coarse {} fine {}", path.length_m, fine.length_m);
        }
    }
}
