//! The DDS domain (`ROS_DOMAIN_ID`) of every test of `tests/tests/`, in one table.
//!
//! The tests are one binary (`tests/tests/main.rs`; `wheel_commands.rs`, which runs
//! alone, is another) and run side by side, so two tests on one domain would hear
//! each other's nodes. No two entries overlap: the
//! table is checked when it compiles. A new DDS test takes a free number here.

/// A domain, or a run of them from `start` (before `end`), per test.
macro_rules! domains {
    ($($(#[$doc:meta])* $name:ident = $start:literal $(.. $end:literal)?;)*) => {
        $(domain!($(#[$doc])* $name = $start $(.. $end)?);)*
        /// Every entry: its name, its first domain and the one after its last.
        const TABLE: &[(&str, u16, u16)] =
            &[$((stringify!($name), $start, end!($start $(, $end)?))),*];
    };
}

macro_rules! domain {
    ($(#[$doc:meta])* $name:ident = $start:literal) => {
        $(#[$doc])*
        pub const $name: u16 = $start;
    };
    ($(#[$doc:meta])* $name:ident = $start:literal .. $end:literal) => {
        $(#[$doc])*
        pub const $name: std::ops::Range<u16> = $start..$end;
    };
}

macro_rules! end {
    ($start:literal) => {
        $start + 1
    };
    ($start:literal, $end:literal) => {
        $end
    };
}

domains! {
    /// What a test that starts no participant passes where a domain is asked
    /// (in-process runs, a page of the docs test's own test): the default one.
    NONE = 0;
    /// docs/SECURITY.md's secured trial: its blocks set `ROS_DOMAIN_ID=7` themselves.
    DOCS_SECURITY_PAGE = 7;
    /// lockstep: bit for bit, the first trial.
    LOCKSTEP_BIT_FOR_BIT = 41;
    /// lockstep: bit for bit, the second trial (another domain, the same bag).
    LOCKSTEP_BIT_FOR_BIT_AGAIN = 42;
    /// lockstep: a controller that never comes.
    LOCKSTEP_CONTROLLER_NEVER_COMES = 43;
    /// lockstep: a controller killed mid-episode.
    LOCKSTEP_CONTROLLER_KILLED = 44;
    /// lockstep: at another tick rate.
    LOCKSTEP_TICK_RATE = 45;
    /// foreign_dds: Cyclone DDS drives a robot.
    FOREIGN_DDS = 46;
    /// bag_play: a Cyclone DDS subscriber.
    BAG_PLAY_CYCLONE = 51;
    /// bag_play: `bag record` of what `bag play` publishes.
    BAG_PLAY_RECORD = 52;
    /// endpoints: every topic's type.
    ENDPOINTS = 53;
    /// cmd_vel: a teleop Twist.
    CMD_VEL_TELEOP = 54;
    /// cmd_vel: a controller publishing Twist.
    CMD_VEL_CONTROLLER = 55;
    /// bag_play: `bag record` beside a lockstep trial.
    BAG_RECORD_BESIDE_LOCKSTEP = 56;
    /// bag_play: `bag record --until-finished`, the simulator leaving.
    BAG_RECORD_UNTIL_FINISHED = 57;
    /// bag_play: `bag record --until-finished`, nobody publishing.
    BAG_RECORD_NOBODY_PUBLISHING = 59;
    /// distributed: two workers.
    DISTRIBUTED_TWO_WORKERS = 71;
    /// distributed: a worker killed.
    DISTRIBUTED_WORKER_KILLED = 72;
    /// rclpy_peers: rclpy of Jazzy meets our nodes.
    RCLPY_JAZZY_MEETS = 81;
    /// rclpy_peers: rclpy of Kilted meets our nodes.
    RCLPY_KILTED_MEETS = 82;
    /// rclpy_peers: a Jazzy observer alone.
    RCLPY_JAZZY_OBSERVER = 83;
    /// rclpy_peers: a Kilted observer alone.
    RCLPY_KILTED_OBSERVER = 84;
    /// malformed_cdr: commands and readings.
    MALFORMED_COMMANDS = 85;
    /// malformed_cdr: batches.
    MALFORMED_BATCHES = 86;
    /// malformed_cdr: scans.
    MALFORMED_SCANS = 87;
    /// rclpy_peers: Jazzy hears `bag play`.
    RCLPY_JAZZY_BAG_PLAY = 88;
    /// rclpy_peers: Kilted hears `bag play`.
    RCLPY_KILTED_BAG_PLAY = 89;
    /// wheel_commands: bad and flooding commands.
    WHEEL_COMMANDS = 90;
    /// worker_batches: bad batches.
    WORKER_BAD_BATCHES = 91;
    /// worker_batches: a flood of batches.
    WORKER_BATCH_FLOOD = 92;
    /// trial_script: `trial.sh` (the trial of an extracted team; bad teams).
    TRIAL_SCRIPT = 93;
    /// worker_faults: a worker stopped.
    WORKER_STOPPED = 161;
    /// worker_faults: a hung worker.
    WORKER_HUNG = 162;
    /// worker_faults: garbage results.
    WORKER_GARBAGE_RESULTS = 163;
    /// worker_faults: a failed episode.
    WORKER_FAILED_EPISODE = 164;
    /// worker_faults: episodes failing on every attempt.
    WORKER_EPISODES_ALWAYS_FAIL = 165;
    /// lockstep: a controller stalled mid-episode.
    LOCKSTEP_CONTROLLER_STALLED = 166;
    /// malformed_cdr: heartbeats and results.
    MALFORMED_HEARTBEATS = 167;
    /// lockstep: two trials side by side.
    LOCKSTEP_TWO_TRIALS = 168;
    /// lockstep: two trials with one trial id.
    LOCKSTEP_ONE_TRIAL_ID = 169;
    /// rclpy_peers: Jazzy publishes what `bag record` records.
    RCLPY_JAZZY_BAG_RECORD = 170;
    /// rclpy_peers: Kilted publishes what `bag record` records.
    RCLPY_KILTED_BAG_RECORD = 171;
    /// rclpy_peers: a Jazzy numpy controller.
    RCLPY_JAZZY_NUMPY_CONTROLLER = 172;
    /// rclpy_peers: a Kilted numpy controller.
    RCLPY_KILTED_NUMPY_CONTROLLER = 173;
    /// docs: the tutorial.
    DOCS_TUTORIAL = 179;
    /// docs: README.md and docs/*.md but the tutorial, one domain a page in turn.
    DOCS_PAGES = 180..200;
    /// security: the open trial of the bit-for-bit test.
    SECURITY_OPEN_TRIAL = 211;
    /// security: the secured trial of the bit-for-bit test.
    SECURITY_SECURED_TRIAL = 212;
    /// security: strangers, open.
    SECURITY_STRANGERS_OPEN = 213;
    /// security: strangers, secured.
    SECURITY_STRANGERS_SECURED = 214;
    /// security: a missing or bad enclave.
    SECURITY_BAD_ENCLAVE = 215;
}

/// Whether no two entries of `table` share a domain, and every one is a valid
/// ROS 2 domain id (0 to 232).
const fn apart(table: &[(&str, u16, u16)]) -> bool {
    let mut i = 0;
    while i < table.len() {
        let (_, start, end) = table[i];
        if start >= end || end > 233 {
            return false;
        }
        let mut j = i + 1;
        while j < table.len() {
            let (_, other_start, other_end) = table[j];
            if start < other_end && other_start < end {
                return false;
            }
            j += 1;
        }
        i += 1;
    }
    true
}

const _: () = assert!(
    apart(TABLE),
    "two tests share a DDS domain (or one is beyond 232): give each its own"
);
