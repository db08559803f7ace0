//! Algorithm 7.2 end to end on the mission files, against seeded Monte Carlo.

mod gen_mav;

use gen_mav::*;
use mavpc_aero::missions::{
    germ_space_mission, load_mission, parse_mission, surrogate_mission, Mission, MissionError,
};
use mavpc_numerics::probability::{EventRule, GermSpaceOptions, Reconstruction};
use std::path::Path;

fn mission(name: &str) -> Mission {
    load_mission(&Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("data/missions/{name}.yaml")))
        .unwrap()
}

/// The Section 7.3 point mass has deterministic velocity per path, so
/// Algorithm 7.1 is exact there: the first-level probabilities must fall in the
/// Monte Carlo 99.9 % intervals.
#[test]
fn first_level_probabilities_match_monte_carlo_on_the_point_mass() {
    let m = mission("ch7_demo");
    let flight = point_mass_flight(&m);
    let run = evaluate(&flight, &m, Reconstruction::Gaussian);
    let mc = monte_carlo(&flight, &m, &run, EventRule::AtPositionOfInterest, 20_000);
    assert_eq!(run.tree.events.len(), 3);
    for k in 0..run.tree.events.len() {
        let p = run.tree.conditional(k, &[]).unwrap();
        let e = mc.conditional(k, &[], 3.29);
        assert!(
            p >= e.lower && p <= e.upper,
            "{}: {p} vs {e:?}",
            run.tree.events[k].name
        );
    }
    let check = run.tree.total_probability_check();
    assert!(
        (check.atom_sum - 1.0).abs() < 1e-12 && check.min_atom > -1e-9,
        "{check:?}"
    );
}

#[test]
fn tree_and_monte_carlo_are_deterministic() {
    let m = mission("ch7_demo");
    let flight = point_mass_flight(&m);
    let (a, b) = (
        evaluate(&flight, &m, Reconstruction::Gaussian),
        evaluate(&flight, &m, Reconstruction::Gaussian),
    );
    assert_eq!(a.tree, b.tree);
    let mc = |r| monte_carlo(&flight, &m, r, EventRule::AtPositionOfInterest, 500);
    assert_eq!(mc(&a), mc(&b));
}

/// The PC (Galerkin, p = 5) moments of the closed loop agree with exact
/// single-germ collocation (24 Gauss–Hermite nodes) over the first 20 s,
/// errors measured against the largest σ of each state in that window: the
/// Galerkin truncation of the order-5 initial state costs ≲ 0.1 % of σ.
#[test]
fn pc_moments_of_the_closed_loop_match_collocation() {
    let m = mission("collision");
    let flight = closed_loop_flight(&m, false);
    let root = mavpc_aero::missions::MissionFlight::root(&flight);
    let (means, covs) = collocation_moments(&m, flight.initial_coefficients(), 24);
    let names = flight.state_names();
    let steps = (20.0 / m.time_grid().dt_s) as usize;
    for name in ["x_E", "y_E", "phi", "psi", "v", "u"] {
        let j = names.iter().position(|s| s == name).unwrap();
        let scale = (1..=steps)
            .map(|t| covs[t][(j, j)].sqrt())
            .fold(0.0, f64::max);
        let (mut mean_err, mut sd_err) = (0.0f64, 0.0f64);
        for t in 1..=steps {
            let sd = covs[t][(j, j)].sqrt();
            mean_err = mean_err.max((root.means[t][j] - means[t][j]).abs() / scale);
            sd_err = sd_err.max((root.covariances[t][(j, j)].sqrt() - sd).abs() / scale);
        }
        assert!(
            mean_err < 1e-4 && sd_err < 2e-3,
            "{name}: mean {mean_err:e}, sd {sd_err:e} of the largest σ"
        );
    }
}

/// Sensing mission: every conditional is a probability, the table has the 15
/// rows of Table 8-2 and success follows the chain rule.
#[test]
fn sensing_tree_structure() {
    let m = mission("sensing");
    let flight = closed_loop_flight(&m, false);
    let run = evaluate(&flight, &m, Reconstruction::Gaussian);
    let rows = run.tree.table_rows();
    assert_eq!(rows.len(), 15);
    assert_eq!(rows[10].label, "P(S3 | S2 ∩ S1)");
    for row in &rows {
        if let Some(p) = row.probability {
            assert!((-1e-12..=1.0 + 1e-12).contains(&p), "{}: {p}", row.label);
        }
    }
    let chain: f64 = (0..4)
        .map(|k| {
            run.tree
                .conditional(k, &(0..k).collect::<Vec<_>>())
                .unwrap_or(0.0)
        })
        .product();
    assert!((run.tree.success_probability(&m.success.mission) - chain).abs() < 1e-15);
}

#[test]
fn mission_errors_name_the_key() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("data/missions/collision.yaml"),
    )
    .unwrap();
    let missing = text.replacen("    kind: no_fly\n", "", 1);
    let err = parse_mission(&missing, "test").unwrap_err().to_string();
    assert!(err.contains("zones[0]") && err.contains("kind"), "{err}");
    let reversed = text.replacen("[110.0, 150.0]", "[150.0, 110.0]", 1);
    let err = parse_mission(&reversed, "test").unwrap_err();
    assert!(
        matches!(&err, MissionError::Invalid { key, .. } if key == "zones[0].x_range_m"),
        "{err}"
    );
    let unknown = text.replacen("required: [RFP]", "required: [RFQ]", 1);
    assert!(parse_mission(&unknown, "test")
        .unwrap_err()
        .to_string()
        .contains("RFQ"));
}

#[test]
fn initial_condition_draws_are_seeded() {
    let m = mission("collision");
    let mavpc_aero::missions::Vehicle::GenMavClosedLoop(vehicle) = &m.vehicle else {
        panic!()
    };
    let initial_conditions = &vehicle.initial_conditions;
    let names = ["int_psi", "u", "psi", "x_E"];
    let (a, b) = (
        initial_conditions.draw(&names, 6).unwrap(),
        initial_conditions.draw(&names, 6).unwrap(),
    );
    assert_eq!(a, b);
    assert!(initial_conditions.draw(&names, 3).is_err());
    assert!(
        a[3].iter().all(|c| *c == 0.0),
        "positions start at the origin without uncertainty"
    );
    assert!(a[0][1].abs() > 0.0 && a[0][1].abs() <= 2.0 * 0.5);
}

/// The germ-space tree (every event a set of germ values of the PC
/// surrogate, every probability the Gaussian measure of ξ-intervals) on both
/// Chapter 8 missions: coherent (atoms ≥ 0 summing to 1), equal to the
/// brute-force germ grid of 20 000 equal-probability nodes within its
/// 1/(2N)-per-boundary resolution, and inside the 99.9 % Monte Carlo interval
/// of the exact model for every probability that has conditioning paths,
/// while Algorithm 7.2's tree on the sensing mission is not even coherent.
#[test]
fn germ_space_tree_is_coherent_and_matches_the_germ_grid_and_monte_carlo() {
    for name in ["collision", "sensing"] {
        let m = mission(name);
        let flight = closed_loop_flight(&m, false);
        let run = evaluate(&flight, &m, Reconstruction::Gaussian);
        let events = &run.tree.events;
        let g = germ_space_mission(&flight, &m, events, &GermSpaceOptions::default())
            .unwrap()
            .unwrap();
        let check = g.total_probability_check();
        assert!(
            check.min_atom >= -1e-12 && (check.atom_sum - 1.0).abs() < 1e-12,
            "{name}: {check:?}"
        );
        let n = 20_000u64;
        let grid = surrogate_mission(&flight, &m, events, n).unwrap().unwrap();
        let resolution = g.intervals.len() as f64 / (2.0 * n as f64) + 1e-12;
        for (mask, (atom, count)) in g.atoms.iter().zip(&grid.mask_counts).enumerate() {
            let brute = *count as f64 / n as f64;
            assert!(
                (atom - brute).abs() <= resolution,
                "{name}: atom {mask:b}: {atom} vs germ grid {brute}"
            );
        }
        let mc = monte_carlo(&flight, &m, &run, EventRule::AtPositionOfInterest, 4_000);
        for row in run.tree.table_rows() {
            let index = |n: &str| events.iter().position(|e| e.name == n).unwrap();
            let given: Vec<usize> = row.given.iter().map(|n| index(n)).collect();
            let e = mc.conditional(index(&row.event), &given, 3.29);
            if e.n == 0 {
                continue;
            }
            let p = g.conditional(index(&row.event), &given).unwrap();
            // (Wilson bounds of 0 or 1 carry round-off.)
            assert!(
                p >= e.lower - 1e-12 && p <= e.upper + 1e-12,
                "{name}: {} germ space {p} vs {e:?}",
                row.label
            );
        }
        let (p, e) = (
            g.success_probability(&m.success.mission),
            mc.success(&m.success.mission, 3.29),
        );
        assert!(p >= e.lower && p <= e.upper, "{name}: success {p} vs {e:?}");
    }
    let sensing = mission("sensing");
    let flight = closed_loop_flight(&sensing, false);
    let check = evaluate(&flight, &sensing, Reconstruction::Gaussian)
        .tree
        .total_probability_check();
    assert!(check.min_atom < -1e-3, "Algorithm 7.2: {check:?}");
    // The point mass has no germ expansion.
    let demo = mission("ch7_demo");
    let pm = point_mass_flight(&demo);
    let pm_run = evaluate(&pm, &demo, Reconstruction::Gaussian);
    let options = GermSpaceOptions::default();
    assert!(
        germ_space_mission(&pm, &demo, &pm_run.tree.events, &options)
            .unwrap()
            .is_none()
    );
    assert!(surrogate_mission(&pm, &demo, &pm_run.tree.events, 10)
        .unwrap()
        .is_none());
}
