//! Readings in, wheel velocities out.

use msgs::foraging_msgs::{FootBotSensors, WheelVelocities};
use msgs::ros::{RosError, RosNode, qos};
use msgs::std_msgs::Header;

use crate::network::{GROUND, INPUTS, LIDAR, LIGHT, Network, PROXIMITY};

/// The network's input vector of one reading, in the order of SPEC §6 (and of
/// the simulator's `SensorReadings::to_inputs`): light, proximity, ground, LiDAR.
pub fn inputs(sensors: &FootBotSensors) -> [f64; INPUTS] {
    let mut inputs = [0.0; INPUTS];
    inputs[LIGHT].copy_from_slice(&sensors.light);
    inputs[PROXIMITY].copy_from_slice(&sensors.proximity);
    inputs[GROUND].copy_from_slice(&sensors.ground);
    inputs[LIDAR].copy_from_slice(&sensors.lidar);
    inputs
}

/// The command answering `sensors`: the network's wheel speeds, stamped and
/// framed as the reading it answers.
pub fn answer(network: &Network, sensors: &FootBotSensors) -> WheelVelocities {
    let speeds = network.activate(&inputs(sensors));
    WheelVelocities {
        header: Header {
            stamp: sensors.header.stamp,
            frame_id: sensors.header.frame_id.clone(),
        },
        left: speeds.left,
        right: speeds.right,
    }
}

/// Answers every reading on `sensors` with a command on `cmd_wheels` until the
/// future is dropped (at shutdown) or DDS fails.
pub async fn run(node: &mut RosNode, network: &Network) -> Result<(), RosError> {
    let control = qos::control();
    let sensors = node.subscription::<FootBotSensors>("sensors", &control)?;
    let commands = node.publisher::<WheelVelocities>("cmd_wheels", &control)?;
    loop {
        let (reading, _) = sensors
            .async_take()
            .await
            .map_err(|e| RosError::Dds(format!("reading sensors: {e:?}")))?;
        commands
            .publish(answer(network, &reading))
            .map_err(|e| RosError::Dds(format!("publishing a command: {e:?}")))?;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::genome::Genome;
    use crate::network::GENOME_LENGTH;
    use msgs::builtin_interfaces::Time;

    /// Reading whose k-th input (in SPEC §6 order) is k.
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
}
