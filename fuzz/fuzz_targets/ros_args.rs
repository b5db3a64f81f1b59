//! The `--ros-args` parser on arbitrary command lines (NUL-separated arguments):
//! it must split them or name what it refuses, never panic, and what it accepts
//! must turn into clap flags.
#![no_main]

use libfuzzer_sys::fuzz_target;
use msgs::ros::RosArgs;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let args = std::iter::once("node").chain(text.split('\0'));
    if let Ok((own, ros)) = RosArgs::split(args) {
        let _ = RosArgs::clap_args(own, &ros);
        for (from, _) in &ros.remappings {
            let _ = ros.remap(from);
        }
    }
});
