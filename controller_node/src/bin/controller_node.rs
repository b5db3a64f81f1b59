//! One foot-bot's controller node.
//!
//! `controller_node (--genome FILE | --log RUN_DIR/log.mcap --generation G) [--robot I]
//! [--ros-args -r __ns:=/footbot_<i> ...]` answers each reading on
//! `<ns>/sensors` with wheel velocities on `<ns>/cmd_wheels` (and/or a Twist on
//! `<ns>/cmd_vel` with `--output`), until SIGINT or SIGTERM; `--lidar-from-scan`
//! takes the LiDAR inputs from a real `<ns>/scan` (docs/HARDWARE.md).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, ValueEnum};
use controller::drive::{DifferentialDrive, FOOT_BOT_WHEEL_DISTANCE};
use controller::lidar::{FOOT_BOT_RADIUS, LidarFolding};
use controller_node::node::{self, ControlOptions, GenomeSource};
use msgs::ros::{Ended, LogLevel, RosArgs, RunningNode, exit_status};

/// Command line of the controller node (flags can also be `-p name:=value`).
#[derive(Debug, Parser)]
#[command(
    name = "controller_node",
    version = msgs::SOFTWARE_VERSION,
    about = "One foot-bot's ANN controller as a ROS 2 node"
)]
struct Args {
    /// Genome file to run.
    #[arg(long, conflicts_with_all = ["log", "generation"], required_unless_present = "log")]
    genome: Option<PathBuf>,
    /// Evolution run log (`log.mcap`) to take the best genome of a generation from.
    #[arg(long, requires = "generation")]
    log: Option<PathBuf>,
    /// The generation whose best genome to run (with `--log`).
    #[arg(long)]
    generation: Option<u32>,
    /// Robot index: the node's namespace is `/footbot_<robot>` unless `-r __ns:=` says otherwise.
    #[arg(long, default_value_t = 0)]
    robot: usize,
    /// Trial id whose readings to answer (the simulator's `--trial-id`, by default
    /// its episode seed); without it, the first trial heard. Readings of other trials
    /// sharing the DDS domain are counted and ignored.
    #[arg(long)]
    trial_id: Option<u64>,
    /// Commands to publish: `wheels` (foraging_msgs/WheelVelocities on
    /// `cmd_wheels`, the simulator's lockstep), `twist` (geometry_msgs/Twist on
    /// `cmd_vel`, for robot drivers and the simulator's free-run), or `both`.
    #[arg(long, value_enum, default_value = "wheels")]
    output: Output,
    /// Distance between the robot's wheels, metres, for `cmd_vel`
    /// (ω = (v_r − v_l) / distance); the foot-bot's is 0.14.
    #[arg(long, default_value_t = FOOT_BOT_WHEEL_DISTANCE)]
    wheel_distance: f64,
    /// Take the 8 LiDAR inputs from sensor_msgs/LaserScan on `scan` (any angle
    /// range and ray count) instead of the readings' `lidar` field.
    #[arg(long)]
    lidar_from_scan: bool,
    /// With `--lidar-from-scan`: metres from the laser to the robot's surface,
    /// subtracted from every range (the foot-bot's radius for the simulator's scan).
    #[arg(long, default_value_t = FOOT_BOT_RADIUS, requires = "lidar_from_scan")]
    lidar_surface_offset: f64,
    /// With `--lidar-from-scan`: radians (counter-clockwise) from the laser's
    /// frame to the robot's, whose 0 is straight ahead.
    #[arg(
        long,
        default_value_t = 0.0,
        requires = "lidar_from_scan",
        allow_negative_numbers = true
    )]
    lidar_angle_offset: f64,
}

/// Which commands the node publishes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Output {
    /// WheelVelocities on `cmd_wheels`.
    Wheels,
    /// Twist on `cmd_vel`.
    Twist,
    /// Both.
    Both,
}

/// The node\'s `main`.
fn main() -> ExitCode {
    exit_status("controller_node", run())
}

fn run() -> anyhow::Result<ExitCode> {
    let (own, ros) = RosArgs::split(std::env::args_os())?;
    let args = Args::parse_from(RosArgs::clap_args(own, &ros));
    let source = match (args.genome, args.log, args.generation) {
        (Some(file), _, _) => GenomeSource::File(file),
        (None, Some(path), Some(generation)) => GenomeSource::Log { path, generation },
        _ => anyhow::bail!("give --genome FILE, or --log FILE with --generation G"),
    };
    let options = ControlOptions {
        wheels: args.output != Output::Twist,
        twist: args.output != Output::Wheels,
        drive: DifferentialDrive::new(args.wheel_distance)?,
        lidar_from_scan: match args.lidar_from_scan {
            true => Some(LidarFolding::new(
                args.lidar_surface_offset,
                args.lidar_angle_offset,
            )?),
            false => None,
        },
        trial: args.trial_id,
    };
    let network = source.network()?;
    let namespace = format!("/{}", msgs::topics::robot_name(args.robot));
    let mut running = RunningNode::start(node::NODE_NAME, &namespace, &ros)?;
    running
        .node()
        .log(LogLevel::Info, &format!("running {source:?}"));
    let ended =
        running.until_shutdown(async |ros_node| node::run(ros_node, &network, &options).await)?;
    // The runtime first (it holds the spinner), then the node: peers see it leave.
    drop(running);
    // SIGINT / SIGTERM is how a controller is meant to stop.
    if let Ended::Done(result) = ended {
        result?;
    }
    Ok(ExitCode::SUCCESS)
}
