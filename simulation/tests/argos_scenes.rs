//! The physics held against ARGoS: every reference scene recorded in ARGoS
//! (`tests/argos/`) runs here and each body's trajectory is compared with ARGoS's; the
//! behaviour each scene shows is checked on its own; and scenes of our own cover what
//! the reference does not, with expectations worked out by hand.

use std::f64::consts::{FRAC_PI_2, PI};

use crate::support::argos::{SCENES, Track, deviations, our_tracks, reference_dir, run_scene};
use simulation::body::{OBJECT_RADIUS, ROBOT_RADIUS};
use simulation::episode::Trace;
use simulation::physics::PhysicsParams;

fn physics() -> PhysicsParams {
    PhysicsParams::default()
}

fn tracks_of(name: &str) -> crate::support::argos::Tracks {
    our_tracks(&run_scene(
        &reference_dir().join(format!("{name}.toml")),
        physics(),
    ))
}

fn extra(name: &str) -> Trace {
    run_scene(
        &reference_dir().join(format!("extra/{name}.toml")),
        physics(),
    )
}

fn speed(track: &Track, from: usize, to: usize) -> f64 {
    let (a, b) = (track[from], track[to]);
    (b.0 - a.0).hypot(b.1 - a.1) / ((to - from) as f64 * 0.1)
}

fn turned(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(2.0 * PI);
    if d > PI { d - 2.0 * PI } else { d }
}

#[test]
fn every_reference_scene_ends_where_argos_ends() {
    for name in SCENES {
        for (entity, d) in deviations(name, physics()) {
            assert!(
                d.matches(),
                "{name}/{entity}: final position {:.4} m from ARGoS's (tolerance {:.3} m)",
                d.final_error,
                d.tolerance()
            );
        }
    }
}

#[test]
fn every_reference_trajectory_stays_within_a_centimetre_of_argos() {
    // Stricter than the final-position criterion: the whole path, every tick.
    for name in SCENES {
        for (entity, d) in deviations(name, physics()) {
            assert!(
                d.max_error <= 0.01,
                "{name}/{entity}: up to {:.4} m from ARGoS's trajectory",
                d.max_error
            );
        }
    }
}

#[test]
fn wall45_slides_along_the_wall_with_its_heading_unchanged() {
    let fb = &tracks_of("wall45")["fb0"];
    // ARGoS: 0.658 m/s = sin45° − 0.07·cos45° along the wall, from tick 14 on.
    let slide = (fb[60].1 - fb[20].1) / 4.0;
    assert!((slide - 0.6576).abs() < 0.01, "slides at {slide} m/s");
    for (x, _, heading) in &fb[20..] {
        assert!((x - ROBOT_RADIUS).abs() < 0.006, "left the wall: x = {x}");
        assert!((heading - 3.0 * PI / 4.0).abs() < 1e-3, "heading {heading}");
    }
}

#[test]
fn push_keeps_the_object_ahead_and_the_robot_at_speed() {
    let t = tracks_of("push");
    let (fb, cyl) = (&t["fb0"], &t["cyl0"]);
    assert!(
        speed(fb, 10, 40) > 0.49,
        "robot slowed to {}",
        speed(fb, 10, 40)
    );
    for k in 10..=40 {
        let gap = cyl[k].1 - fb[k].1;
        assert!(
            gap > ROBOT_RADIUS + OBJECT_RADIUS - 0.01 && gap <= ROBOT_RADIUS + OBJECT_RADIUS,
            "tick {k}: object {gap} m ahead"
        );
        assert!(
            (cyl[k].0 - 1.0).abs() < 1e-3,
            "object drifted to x = {}",
            cyl[k].0
        );
    }
    assert!(cyl[40].1 - 1.3 > 1.7, "pushed {} m", cyl[40].1 - 1.3);
}

#[test]
fn shove_moves_the_standing_robot_on_at_half_speed() {
    let t = tracks_of("shove");
    let (a, b) = (&t["fb0"], &t["fb1"]);
    assert!(b[20].1 - 1.4 > 0.8, "B shoved {} m", b[20].1 - 1.4);
    for track in [a, b] {
        let v = speed(track, 10, 20);
        assert!((v - 0.5).abs() < 0.02, "moves on at {v} m/s");
    }
}

#[test]
fn headon_robots_stop_dead_and_stay_locked() {
    let t = tracks_of("headon");
    for track in [&t["fb0"], &t["fb1"]] {
        assert!(
            speed(track, 7, 20) < 0.001,
            "creeps at {}",
            speed(track, 7, 20)
        );
        assert!(
            track.iter().all(|p| (p.0 - 1.0).abs() < 1e-9),
            "slid sideways"
        );
    }
}

#[test]
fn spin_turns_at_the_commanded_rate() {
    let fb = &tracks_of("spin")["fb0"];
    for k in 2..20 {
        let w = turned(fb[k].2, fb[k + 1].2) / 0.1;
        assert!((w - 1.0 / 0.14).abs() < 1e-3, "tick {k}: {w} rad/s");
    }
}

#[test]
fn a_robot_against_a_wall_turns_at_the_commanded_rate_and_leaves_it() {
    let t = our_tracks(&extra("turn_at_wall"));
    let fb = &t["fb0"];
    // ω = (0.9 − 1.0)/0.14: 29 ticks of 0.1 s after the first (9 of 10 sub-steps).
    let expected = -0.1 / 0.14 * (2.9 + 0.09);
    let total: f64 = fb.windows(2).map(|w| turned(w[0].2, w[1].2)).sum();
    assert!(
        (total - expected).abs() < 0.01,
        "turned {total} rad, expected {expected}"
    );
    assert!(fb[30].0 > 0.4, "still at the wall: x = {}", fb[30].0);
}

#[test]
fn a_grazing_robot_slides_along_the_wall_almost_at_full_speed() {
    let t = our_tracks(&extra("graze"));
    let fb = &t["fb0"];
    let first = fb
        .iter()
        .position(|p| p.0 <= ROBOT_RADIUS)
        .expect("never reached the wall");
    let slide = (fb[40].1 - fb[first + 5].1) / ((35 - first) as f64 * 0.1);
    let expected = (5f64).to_radians().cos() - 0.07 * (5f64).to_radians().sin();
    assert!(
        (slide - expected).abs() < 0.005,
        "slides at {slide}, expected {expected}"
    );
}

#[test]
fn an_off_centre_push_shoves_the_object_aside_and_the_robot_drives_on() {
    let t = our_tracks(&extra("offcentre_push"));
    let (fb, cyl) = (&t["fb0"], &t["cyl0"]);
    assert!(
        cyl[30].0 > 1.06 + 0.02,
        "object not shoved aside: x = {}",
        cyl[30].0
    );
    assert!(fb[30].1 > cyl[30].1, "the object is still ahead");
    assert!(
        speed(fb, 20, 30) > 0.45,
        "robot slowed to {}",
        speed(fb, 20, 30)
    );
}

#[test]
fn pushing_an_object_into_a_wall_stops_both_without_passing_through() {
    let t = our_tracks(&extra("push_into_wall"));
    let (fb, cyl) = (&t["fb0"], &t["cyl0"]);
    for k in 0..=30 {
        assert!(
            cyl[k].0 >= OBJECT_RADIUS - 0.01,
            "tick {k}: object in the wall"
        );
        let gap = fb[k].0 - cyl[k].0;
        assert!(
            gap >= ROBOT_RADIUS + OBJECT_RADIUS - 0.01,
            "tick {k}: robot in the object"
        );
    }
    assert!(
        (cyl[30].0 - OBJECT_RADIUS).abs() < 0.01,
        "object stopped at {}",
        cyl[30].0
    );
    assert!(
        speed(fb, 25, 30) < 0.001 && speed(cyl, 25, 30) < 0.001,
        "still moving"
    );
}

#[test]
fn three_jammed_robots_lock_without_squeezing_anyone_out() {
    let trace = extra("jam3");
    for record in &trace.ticks {
        let p: Vec<_> = record.robots.iter().map(|r| r.pose).collect();
        let (cx, cy) = (
            p.iter().map(|q| q.x).sum::<f64>() / 3.0,
            p.iter().map(|q| q.y).sum::<f64>() / 3.0,
        );
        assert!(
            (cx - 1.0).abs() < 1e-3 && (cy - 3.0).abs() < 1e-3,
            "centre moved"
        );
        for i in 0..3 {
            for j in i + 1..3 {
                let d = (p[i].x - p[j].x).hypot(p[i].y - p[j].y);
                assert!(
                    d > 2.0 * ROBOT_RADIUS - 0.02,
                    "overlap {}",
                    2.0 * ROBOT_RADIUS - d
                );
            }
        }
    }
    let t = our_tracks(&trace);
    for track in t.values() {
        assert!(
            speed(track, 20, 30) < 0.01,
            "not locked: {}",
            speed(track, 20, 30)
        );
    }
}

#[test]
fn on_the_slope_a_robot_against_a_side_wall_climbs_on() {
    let t = our_tracks(&extra("slope_wall"));
    let fb = &t["fb0"];
    let expected = 0.2 * ((10f64).to_radians().cos() - 0.07 * (10f64).to_radians().sin());
    let climb = speed(fb, 40, 80);
    assert!(
        (climb - expected).abs() < 0.005,
        "climbs at {climb}, expected {expected}"
    );
    assert!(
        fb[80].0 - ROBOT_RADIUS < 0.006,
        "not at the wall: x = {}",
        fb[80].0
    );
    assert!(fb[80].2 > FRAC_PI_2, "heading {}", fb[80].2);
}
