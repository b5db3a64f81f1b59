//! A controller's answer to one reading: the network's wheel speeds for one
//! `foraging_msgs/FootBotSensors`, stamped as the reading. Pure, so the in-process
//! trial and the controller node over DDS answer alike.

use msgs::foraging_msgs::{FootBotSensors, WheelVelocities};
use msgs::std_msgs::Header;

use crate::network::{INPUTS, Network, input_vector};

/// The network's input vector of one reading ([`input_vector`]).
pub fn inputs(sensors: &FootBotSensors) -> [f64; INPUTS] {
    input_vector(
        &sensors.light,
        &sensors.proximity,
        &sensors.ground,
        &sensors.lidar,
    )
}

/// The command answering `sensors`: the network's wheel speeds, stamped,
/// framed and of the trial of the reading it answers.
pub fn answer(network: &Network, sensors: &FootBotSensors) -> WheelVelocities {
    let speeds = network.activate(&inputs(sensors));
    WheelVelocities {
        header: Header {
            stamp: sensors.header.stamp,
            frame_id: sensors.header.frame_id.clone(),
        },
        trial: sensors.trial,
        left: speeds.left,
        right: speeds.right,
    }
}

/// The reading with its LiDAR inputs replaced by `sectors` (those of the
/// latest scan), if there are any.
pub fn with_lidar(mut reading: FootBotSensors, sectors: Option<[f64; 8]>) -> FootBotSensors {
    if let Some(sectors) = sectors {
        reading.lidar = sectors;
    }
    reading
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::genome::GENOME_LENGTH;
    use crate::genome::Genome;
    use msgs::builtin_interfaces::Time;

    /// Reading whose k-th input (in MODEL.md §6 order) is k.
    fn numbered() -> FootBotSensors {
        let mut s = FootBotSensors::default();
        for (k, v) in s.light.iter_mut().enumerate() {
            *v = k as f64;
        }
        for (k, v) in s.proximity.iter_mut().enumerate() {
            *v = (24 + k) as f64;
        }
        for (k, v) in s.ground.iter_mut().enumerate() {
            *v = (48 + k) as f64;
        }
        for (k, v) in s.lidar.iter_mut().enumerate() {
            *v = (52 + k) as f64;
        }
        s
    }

    #[test]
    fn inputs_are_light_proximity_ground_lidar() {
        let inputs = inputs(&numbered());
        for (k, value) in inputs.iter().enumerate() {
            assert_eq!(*value, k as f64);
        }
    }

    #[test]
    fn the_answer_carries_the_readings_stamp_and_the_networks_speeds() {
        // All genes zero: every unit sums to 0, sigmoid(0) = 0.5, so both wheels
        // turn at 0.5 m/s whatever the inputs.
        let network = Network::new(&Genome::from_genes(&[0.0; GENOME_LENGTH]).unwrap());
        let mut reading = numbered();
        reading.header.stamp = Time {
            sec: 3,
            nanosec: 400_000_000,
        };
        reading.header.frame_id = "footbot_1/base_link".into();
        let command = answer(&network, &reading);
        assert_eq!(command.header, reading.header);
        assert_eq!((command.left, command.right), (0.5, 0.5));
    }

    #[test]
    fn left_and_right_are_not_swapped() {
        // Output biases only: output 0 (v_r) gets +40 → 1.0, output 1 (v_l) −40 → ~0.
        let mut genes = [0.0; GENOME_LENGTH];
        genes[GENOME_LENGTH - 2] = 40.0;
        genes[GENOME_LENGTH - 1] = -40.0;
        let network = Network::new(&Genome::from_genes(&genes).unwrap());
        let command = answer(&network, &numbered());
        assert_eq!(command.right, 1.0);
        assert!(command.left < 1e-15);
    }

    #[test]
    fn the_answer_is_of_the_readings_trial() {
        let network = Network::new(&Genome::from_genes(&[0.0; GENOME_LENGTH]).unwrap());
        let mut reading = numbered();
        reading.trial = u64::MAX - 1;
        assert_eq!(answer(&network, &reading).trial, u64::MAX - 1);
    }
}
