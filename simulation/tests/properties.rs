//! Properties that hold whatever the genomes and the seed (MODEL.md §1–4).

use controller::{Behaviour, Network};
use proptest::prelude::*;
use simulation::arena::{ARENA_LENGTH, ARENA_WIDTH};
use simulation::body::{OBJECT_RADIUS, ROBOT_RADIUS};
use simulation::episode::{Scenario, Trace, run_episode_traced};

/// How far two bodies may overlap at the end of a tick. dynamics2d pushes an overlap apart
/// only beyond its collision slop of 0.1 m, so the overlaps made at impact persist: 2–16 mm
/// between bodies in contact (docs/MODEL.md §3, "collision slop").
const OVERLAP_TOLERANCE: f64 = 0.025;
/// How far a body's rim may sink into a wall, for the same reason.
const WALL_TOLERANCE: f64 = 0.025;

fn genome() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(-4.0f64..4.0, controller::network::GENOME_LENGTH)
}

fn behaviour() -> impl Strategy<Value = Behaviour> {
    prop::sample::select(Behaviour::ALL.to_vec())
}

fn check_trace(trace: &Trace) -> Result<(), TestCaseError> {
    for record in &trace.ticks {
        let mut discs: Vec<(f64, f64, f64)> = record
            .robots
            .iter()
            .map(|r| (r.pose.x, r.pose.y, ROBOT_RADIUS))
            .collect();
        discs.extend(
            record
                .objects
                .iter()
                .flatten()
                .map(|p| (p.x, p.y, OBJECT_RADIUS)),
        );
        for (i, &(x, y, r)) in discs.iter().enumerate() {
            prop_assert!(
                x >= r - WALL_TOLERANCE && x <= ARENA_WIDTH - r + WALL_TOLERANCE,
                "tick {}: body {i} at x = {x} leaves the arena",
                record.tick
            );
            prop_assert!(
                y >= r - WALL_TOLERANCE && y <= ARENA_LENGTH - r + WALL_TOLERANCE,
                "tick {}: body {i} at y = {y} leaves the arena",
                record.tick
            );
            for (j, &(x2, y2, r2)) in discs.iter().enumerate().skip(i + 1) {
                let gap = (x - x2).hypot(y - y2) - r - r2;
                prop_assert!(
                    gap > -OVERLAP_TOLERANCE,
                    "tick {}: bodies {i} and {j} overlap by {}",
                    record.tick,
                    -gap
                );
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    #[test]
    fn bodies_stay_in_the_arena_and_apart(genes in genome(), other in genome(), behaviour in behaviour(), robots in 1usize..=8, seed in any::<u64>()) {
        let mut scenario = Scenario::for_behaviour(behaviour, robots);
        scenario.setting.ticks = 200;
        let (a, b) = (Network::from_genes(&genes).unwrap(), Network::from_genes(&other).unwrap());
        let controllers: Vec<&Network> = (0..robots).map(|i| if i % 2 == 0 { &a } else { &b }).collect();
        let (result, trace) = run_episode_traced(&scenario, seed, &controllers).unwrap();
        check_trace(&trace)?;
        // An object needs at least one tick in the goal area per delivery, and each of
        // the M objects is delivered at most once per tick.
        prop_assert!(result.deliveries <= scenario.objects as u32 * scenario.setting.ticks);
    }

    #[test]
    fn every_sensor_value_is_in_the_unit_interval(genes in genome(), robots in 1usize..=8, seed in any::<u64>()) {
        let mut scenario = Scenario::full_task(robots);
        scenario.setting.ticks = 60;
        let network = Network::from_genes(&genes).unwrap();
        let mut episode = simulation::episode::Episode::new(&scenario, seed).unwrap();
        while !episode.is_finished() {
            let mut commands = Vec::new();
            for readings in episode.all_sensors() {
                let inputs = readings.to_inputs();
                prop_assert!(inputs.iter().all(|v| (0.0..=1.0).contains(v)), "{inputs:?}");
                commands.push(network.activate(&inputs));
            }
            episode.step(&commands).unwrap();
        }
    }
}

/// Source to target is at least 4 m (source's lower edge y = 5 to target's upper edge
/// y = 1), and nothing moves faster than 1.5 m/s (downhill robots), so one object makes
/// at most one delivery per 4 / 1.5 s ≈ 27 ticks: ≤ 10 × ⌈600 / 26⌉ = 240 in an episode.
#[test]
fn deliveries_in_the_full_task_never_exceed_what_travel_time_allows() {
    let genes: Vec<f64> = (0..506)
        .map(|i| ((i * 7919) % 13) as f64 / 6.0 - 1.0)
        .collect();
    let network = Network::from_genes(&genes).unwrap();
    let scenario = Scenario::full_task(8);
    for seed in 0..4 {
        let result = simulation::episode::run_episode(&scenario, seed, &[&network; 8]).unwrap();
        assert!(result.deliveries <= 240);
    }
}
