//! What this build can do: the work that needs DDS is compiled in by the `ros2`
//! feature (on by default); a build without it says so instead of trying.

pub use msgs::WithoutRos2;

/// `work` (as the command line names it: `--workers dds`, `bag play`) asked of
/// this evolution_node, built without the `ros2` feature.
pub fn without_ros2(work: &'static str) -> WithoutRos2 {
    WithoutRos2 {
        program: "evolution_node",
        work,
    }
}
