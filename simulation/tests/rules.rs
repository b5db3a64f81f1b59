//! The simulator's rules on constructed scenes, each with its expectation worked out by
//! hand (MODEL.md §2–5). Scenes put bodies where they cannot interfere with one another.

use std::f64::consts::FRAC_PI_2;

use controller::{Behaviour, WheelSpeeds};
use simulation::arena::Area;
use simulation::body::{OBJECT_RADIUS, Point, Pose, ROBOT_RADIUS};
use simulation::episode::{Episode, Layout, Scenario};
use simulation::slope::{SlideRest, SlopeSpeedRule};

const STILL: WheelSpeeds = WheelSpeeds {
    left: 0.0,
    right: 0.0,
};
const FULL: WheelSpeeds = WheelSpeeds {
    left: 1.0,
    right: 1.0,
};

/// Objects parked in the source's far corner row, out of every robot's way.
fn parked_objects(count: usize) -> Vec<Point> {
    (0..count)
        .map(|i| Point {
            x: 0.06 + 0.11 * i as f64,
            y: 5.94,
        })
        .collect()
}

fn scene(behaviour: Behaviour, robots: Vec<Pose>, objects: Vec<Point>) -> Episode {
    let mut scenario = Scenario::for_behaviour(behaviour, robots.len());
    scenario.objects = objects.len();
    Episode::with_layout(&scenario, 1, &Layout { robots, objects }).expect("valid layout")
}

fn run(episode: &mut Episode, ticks: u32, commands: &[WheelSpeeds]) -> u32 {
    (0..ticks)
        .map(|_| episode.step(commands).expect("step").delivered)
        .sum()
}

#[test]
fn uphill_a_robot_drives_at_a_fifth_of_its_wheel_speed() {
    // Full speed, heading +y on the slope: 1 m/s × 0.2 = 0.2 m/s. The drive reaches it in
    // the first tick (needs 1.6 kg × 0.2 m/s = 0.32 N·s at 0.15 N·s per sub-step), so
    // over the next 10 ticks (1 s) the robot climbs 0.2 m.
    let mut episode = scene(
        Behaviour::Generalist,
        vec![Pose {
            x: 1.0,
            y: 3.0,
            heading: FRAC_PI_2,
        }],
        parked_objects(2),
    );
    run(&mut episode, 1, &[FULL]);
    let y0 = episode.robot_poses()[0].y;
    run(&mut episode, 10, &[FULL]);
    let climbed = episode.robot_poses()[0].y - y0;
    assert!((climbed - 0.2).abs() < 1e-3, "climbed {climbed} m in 1 s");
}

#[test]
fn downhill_a_robot_drives_at_one_and_a_half_times_its_wheel_speed() {
    // Heading −y: 1.5 m/s, reached within 2 ticks (2.4 N·s at 0.15 N·s per sub-step = 16
    // sub-steps). From tick 2 to tick 7 (0.5 s) it descends 0.75 m, still on the slope.
    let mut episode = scene(
        Behaviour::Generalist,
        vec![Pose {
            x: 1.0,
            y: 4.8,
            heading: -FRAC_PI_2,
        }],
        parked_objects(2),
    );
    run(&mut episode, 2, &[FULL]);
    let y0 = episode.robot_poses()[0].y;
    run(&mut episode, 5, &[FULL]);
    let descended = y0 - episode.robot_poses()[0].y;
    assert!(
        (descended - 0.75).abs() < 2e-3,
        "descended {descended} m in 0.5 s"
    );
}

#[test]
fn on_flat_ground_a_robot_drives_at_its_wheel_speed_and_turns_on_the_spot() {
    // Heading +x in the source at 1 m/s. From rest the drive's 15 N on 1.68 kg (body and
    // gripper) adds 0.0893 m/s per 0.01 s sub-step, positions moving before velocities
    // (Chipmunk): tick 1 ends at 0.893 m/s, tick 2 covers 0.00893 + 0.00982 + 8 × 0.01
    // = 0.09875 m and ends at 1 m/s; ticks 3..11 cover 0.1 m each: 0.99875 m from tick 1
    // to 11. Then v_r = 0.07, v_l = 0: ω = 0.5 rad/s, reached in one sub-step (150 N·m).
    let mut episode = scene(
        Behaviour::Generalist,
        vec![Pose {
            x: 0.3,
            y: 5.5,
            heading: 0.0,
        }],
        vec![],
    );
    run(&mut episode, 1, &[FULL]);
    let x0 = episode.robot_poses()[0].x;
    run(&mut episode, 10, &[FULL]);
    let moved = episode.robot_poses()[0].x - x0;
    assert!((moved - 0.99875).abs() < 1e-5, "moved {moved} m");
    let turn = WheelSpeeds {
        left: 0.0,
        right: 0.07,
    };
    run(&mut episode, 1, &[turn]);
    let h0 = episode.robot_poses()[0].heading;
    run(&mut episode, 10, &[turn]);
    assert!((episode.robot_poses()[0].heading - h0 - 0.5).abs() < 1e-3);
}

#[test]
fn an_object_released_on_the_slope_slides_into_the_cache_and_stays() {
    // Released at y = 4: floor friction (1.49 N on 0.1 kg: 0.149 m/s per 0.01 s sub-step)
    // takes it to the slope's 0.5 m/s in 4 sub-steps, positions moving before
    // velocities: the first second covers 0 + 0.00149 + 0.00298 + 0.00447 + 96 × 0.005
    // = 0.48894 m. It crosses y = 2 after about 4 s, then friction stops it within
    // ~1 cm: it rests in the cache just below the slope's foot and is not delivered (the
    // goal is the target).
    let robot = Pose {
        x: 1.8,
        y: 5.8,
        heading: 0.0,
    };
    let mut episode = scene(
        Behaviour::Generalist,
        vec![robot],
        vec![Point { x: 1.0, y: 4.0 }],
    );
    run(&mut episode, 10, &[STILL]);
    let y1 = episode.object(0).unwrap().y;
    assert!(
        (4.0 - y1 - 0.48894).abs() < 1e-9,
        "slid {} m in the first second",
        4.0 - y1
    );
    let delivered = run(&mut episode, 60, &[STILL]);
    let rest = episode.object(0).unwrap();
    assert_eq!(delivered, 0);
    assert_eq!(Area::at(rest.y), Area::Cache);
    assert!(rest.y > 1.98, "came to rest at y = {}", rest.y);
    assert!((rest.x - 1.0).abs() < 1e-6, "slid straight down");
}

#[test]
fn a_delivery_is_counted_once_and_the_object_reappears_free_in_the_initial_area() {
    // An object placed in the target counts after the first tick's physics, exactly once,
    // and respawns in the source (the generalist's initial area) clear of every body.
    let robots = vec![
        Pose {
            x: 1.0,
            y: 5.5,
            heading: 0.0,
        },
        Pose {
            x: 0.5,
            y: 5.3,
            heading: 1.0,
        },
    ];
    let mut objects = parked_objects(9);
    objects.push(Point { x: 1.0, y: 0.5 });
    let mut episode = scene(Behaviour::Generalist, robots, objects);
    let first = episode.step(&[STILL, STILL]).unwrap();
    assert_eq!(first.delivered, 1);
    let respawned = episode
        .object(9)
        .expect("respawned at once: the source has room");
    assert_eq!(Area::at(respawned.y), Area::Source);
    for (j, other) in (0..9).map(|j| (j, episode.object(j).unwrap())) {
        let gap = (respawned.x - other.x).hypot(respawned.y - other.y);
        assert!(gap >= 2.0 * OBJECT_RADIUS, "overlaps object {j}");
    }
    for robot in episode.robot_poses() {
        assert!(
            (respawned.x - robot.x).hypot(respawned.y - robot.y) >= OBJECT_RADIUS + ROBOT_RADIUS
        );
    }
    assert_eq!(run(&mut episode, 20, &[STILL, STILL]), 0, "counted once");
    assert_eq!(episode.deliveries(), 1);
}

#[test]
fn a_dropper_delivers_an_object_as_soon_as_it_slides_into_the_cache() {
    // Dropper: goal = cache. Released at y = 2.5, the object reaches y < 2 after ~1 s.
    let robot = Pose {
        x: 1.8,
        y: 5.8,
        heading: 0.0,
    };
    let mut episode = scene(
        Behaviour::Dropper,
        vec![robot],
        vec![Point { x: 1.0, y: 2.5 }],
    );
    let delivered = run(&mut episode, 12, &[STILL]);
    assert_eq!(delivered, 1);
    assert_eq!(Area::at(episode.object(0).unwrap().y), Area::Source);
}

#[test]
fn a_robot_pushes_an_object_readily_and_shoves_a_standing_robot_on() {
    // On the flat source. Robot A drives +x at 0.5 m/s with an object touching its
    // front: the object's floor friction (1.49 N) is a tenth of A's drive (15 N), so
    // after 1 s both have moved ~0.5 m. Robot C drives +x at 1 m/s into robot B, which
    // stands 0.13 m ahead and is commanded to stand still: as in ARGoS (scene `shove`)
    // the impact is perfectly inelastic (equal masses: both at 0.5 m/s), and then C's
    // 15 N drive and B's 15 N brake cancel, so the pair moves on at 0.5 m/s. C reaches
    // B after ~0.17 s, so B is shoved ≈ 0.5 m/s × 0.83 s ≈ 0.41 m in the first second.
    let a = Pose {
        x: 0.3,
        y: 5.75,
        heading: 0.0,
    };
    let object = Point {
        x: 0.3 + ROBOT_RADIUS + OBJECT_RADIUS + 0.001,
        y: 5.75,
    };
    let c = Pose {
        x: 0.3,
        y: 5.25,
        heading: 0.0,
    };
    let b = Pose {
        x: 0.3 + 2.0 * ROBOT_RADIUS + 0.13,
        y: 5.25,
        heading: 0.0,
    };
    let half = WheelSpeeds {
        left: 0.5,
        right: 0.5,
    };
    let mut episode = scene(Behaviour::Generalist, vec![a, c, b], vec![object]);
    run(&mut episode, 10, &[half, FULL, STILL]);
    let pushed = episode.object(0).unwrap().x - object.x;
    assert!(pushed > 0.45, "object pushed only {pushed} m");
    let shoved = episode.robot_poses()[2].x - b.x;
    assert!(
        (shoved - 0.41).abs() < 0.05,
        "robot B was shoved {shoved} m"
    );
    let ([vb, _], _) = episode.physics().robot_velocity(2);
    let ([vc, _], _) = episode.physics().robot_velocity(1);
    assert!(
        (vb - 0.5).abs() < 0.02 && (vc - 0.5).abs() < 0.02,
        "B {vb}, C {vc} m/s"
    );
}

#[test]
fn with_slide_rest_cache_an_object_that_slides_into_the_cache_rests_at_a_random_spot_of_it() {
    // The object of the test above, with the other reading of where a slid object
    // stops: on crossing from the slope into the cache it is moved to a random free
    // spot of the cache, not left at the slope's foot (y just below 2).
    let robot = Pose {
        x: 1.8,
        y: 5.8,
        heading: 0.0,
    };
    let mut scenario = Scenario::for_behaviour(Behaviour::Generalist, 1);
    scenario.objects = 1;
    scenario.setting.slide_rest = SlideRest::Cache;
    let layout = Layout {
        robots: vec![robot],
        objects: vec![Point { x: 1.0, y: 4.0 }],
    };
    let mut episode = Episode::with_layout(&scenario, 1, &layout).unwrap();
    let delivered = run(&mut episode, 70, &[STILL]);
    let rest = episode.object(0).unwrap();
    assert_eq!(delivered, 0);
    assert_eq!(Area::at(rest.y), Area::Cache);
    assert!(rest.y < 1.95, "left at the slope's foot: y = {}", rest.y);
    assert!((rest.x - 1.0).abs() > 1e-6, "not moved: x = {}", rest.x);
}

fn scene_in(scenario: &Scenario, robots: Vec<Pose>, objects: Vec<Point>) -> Episode {
    let mut scenario = *scenario;
    scenario.robots = robots.len();
    scenario.objects = objects.len();
    Episode::with_layout(&scenario, 1, &Layout { robots, objects }).expect("valid layout")
}

#[test]
fn with_a_slide_speed_of_a_quarter_an_object_slides_down_at_a_quarter() {
    // The object of `an_object_released_on_the_slope_slides_into_the_cache_and_stays`
    // with slide_speed = 0.25: floor friction (0.149 m/s per sub-step) reaches 0.25 m/s
    // in 2 sub-steps, positions moving before velocities: the first second covers
    // 0 + 0.00149 + 98 × 0.0025 = 0.24649 m.
    let mut scenario = Scenario::for_behaviour(Behaviour::Generalist, 1);
    scenario.setting.physics.slide_speed = 0.25;
    let robot = Pose {
        x: 1.8,
        y: 5.8,
        heading: 0.0,
    };
    let mut episode = scene_in(&scenario, vec![robot], vec![Point { x: 1.0, y: 4.0 }]);
    run(&mut episode, 10, &[STILL]);
    let slid = 4.0 - episode.object(0).unwrap().y;
    assert!(
        (slid - 0.24649).abs() < 1e-9,
        "slid {slid} m in the first second"
    );
    // It keeps 0.25 m/s down the slope: 1.5 m in the next 6 s (still above y = 2).
    run(&mut episode, 60, &[STILL]);
    let slid = 4.0 - episode.object(0).unwrap().y;
    assert!((slid - 1.74649).abs() < 1e-9, "slid {slid} m in 7 s");
}

#[test]
fn the_continuous_slope_rule_scales_the_speed_with_the_uphill_component() {
    // Full speed on the slope, heading 30° above +x: u = sin 30° = 1/2. The sign rule
    // gives 0.2 m/s, the continuous one 0.5·0.2 + 0.5·1 = 0.6 m/s. The drive reaches
    // either within the first tick (0.6 m/s × 1.68 kg = 1.008 N·s at 0.15 N·s per
    // sub-step), so over the next second the robot covers 0.2 or 0.6 m.
    let start = Pose {
        x: 0.5,
        y: 2.5,
        heading: std::f64::consts::FRAC_PI_6,
    };
    let distance = |rule: SlopeSpeedRule, start: Pose| {
        let mut scenario = Scenario::for_behaviour(Behaviour::Generalist, 1);
        scenario.setting.slope_speed_rule = rule;
        let mut episode = scene_in(&scenario, vec![start], parked_objects(2));
        run(&mut episode, 1, &[FULL]);
        let p0 = episode.robot_poses()[0];
        run(&mut episode, 10, &[FULL]);
        let p1 = episode.robot_poses()[0];
        ((p1.x - p0.x).hypot(p1.y - p0.y), p1)
    };
    let (sign, _) = distance(SlopeSpeedRule::Sign, start);
    let (continuous, _) = distance(SlopeSpeedRule::Continuous, start);
    assert!((sign - 0.2).abs() < 1e-3, "sign rule: {sign} m in 1 s");
    assert!(
        (continuous - 0.6).abs() < 1e-3,
        "continuous rule: {continuous} m in 1 s"
    );
    // Straight up and straight down the two readings agree bit for bit.
    for heading in [FRAC_PI_2, -FRAC_PI_2] {
        let start = Pose {
            x: 1.0,
            y: 3.5,
            heading,
        };
        assert_eq!(
            distance(SlopeSpeedRule::Sign, start),
            distance(SlopeSpeedRule::Continuous, start)
        );
    }
}

#[test]
fn wall_friction_slows_a_robot_sliding_along_a_wall() {
    // On a flat floor a robot drives at 1 m/s heading 135° into the west wall: the
    // wall takes the normal part of its velocity, and it slides north along the wall.
    // Without friction nothing slows the tangential part, so after a settling second
    // it slides at the full 1/√2 m/s; with friction it slides slower, the more so the
    // higher the coefficient.
    let slide = |wall_friction: f64| {
        let mut scenario = Scenario::for_behaviour(Behaviour::Generalist, 1);
        scenario.setting.physics.wall_friction = wall_friction;
        scenario.floor = simulation::arena::Floor::Flat;
        let start = Pose {
            x: ROBOT_RADIUS + 0.05,
            y: 1.0,
            heading: 0.75 * std::f64::consts::PI,
        };
        let mut episode = scene_in(&scenario, vec![start], vec![]);
        run(&mut episode, 10, &[FULL]);
        let y0 = episode.robot_poses()[0].y;
        run(&mut episode, 5, &[FULL]);
        (episode.robot_poses()[0].y - y0) / 0.5
    };
    let frictionless = slide(0.0);
    let argos = slide(simulation::physics::BODY_WALL_FRICTION);
    let rough = slide(0.5);
    assert!(
        (frictionless - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-3,
        "frictionless: {frictionless} m/s"
    );
    assert!(
        argos < frictionless - 0.01 && rough < argos - 0.05,
        "0: {frictionless}, 0.07: {argos}, 0.5: {rough} m/s"
    );
}

#[test]
fn body_friction_drags_a_robot_struck_obliquely_along_the_strikers_motion() {
    // On the flat source robot A drives at 1 m/s heading 45° into robot B, which stands
    // just east of it braking. The contact's normal runs along the line of centres;
    // friction adds an impulse along A's tangential motion (+y) on B. Without friction
    // B only feels the normal, which tilts below +x as A climbs past it, so B is pushed
    // south; with friction it is dragged north, the more so the higher the coefficient.
    let drag = |body_friction: f64| {
        let mut scenario = Scenario::for_behaviour(Behaviour::Generalist, 2);
        scenario.setting.physics.body_friction = body_friction;
        let a = Pose {
            x: 0.5,
            y: 5.2,
            heading: std::f64::consts::FRAC_PI_4,
        };
        let b = Pose {
            x: 0.5 + 2.0 * ROBOT_RADIUS + 0.001,
            y: 5.2,
            heading: 0.0,
        };
        let mut episode = scene_in(&scenario, vec![a, b], vec![]);
        run(&mut episode, 5, &[FULL, STILL]);
        episode.robot_poses()[1].y - b.y
    };
    let frictionless = drag(0.0);
    let argos = drag(simulation::physics::BODY_FRICTION);
    let rough = drag(0.98);
    assert!(
        frictionless < 0.0,
        "frictionless: B moved {frictionless} m north"
    );
    assert!(
        argos > frictionless && rough > argos,
        "0: {frictionless}, 0.49: {argos}, 0.98: {rough} m north"
    );
}
