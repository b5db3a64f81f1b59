//! The DDS profile of a [`Qos`], and a registered topic's endpoints.

use ros2_client::qos::{Durability as DdsDurability, History, WhenFull};
use ros2_client::{Publisher, QosProfile, Subscription};
use serde::Serialize;
use serde::de::DeserializeOwned;

use super::{RosError, RosNode};
use crate::RosMessage;
use crate::qos::{Durability, Qos, Reliability};
use crate::topics::Topic;

/// The ros2-client profile of `qos`.
pub fn profile(qos: Qos) -> QosProfile {
    let policies = qos.policies;
    let profile = match policies.reliability {
        Reliability::Reliable => {
            QosProfile::publisher_default().reliability_reliable(WhenFull::Wait(qos.max_blocking))
        }
        Reliability::BestEffort => QosProfile::publisher_default().reliability_best_effort(),
    };
    profile
        .durability(match policies.durability {
            Durability::Volatile => DdsDurability::Volatile,
            Durability::TransientLocal => DdsDurability::TransientLocal,
        })
        .history(History::KeepLast {
            depth: policies.depth as usize,
        })
}

impl<T: RosMessage + Serialize> Topic<T> {
    /// A publisher on the topic, with its QoS.
    pub fn publisher(&self, node: &mut RosNode) -> Result<Publisher<T>, RosError> {
        node.publisher::<T>(self.name(), &profile(self.qos()))
    }
}

impl<T: RosMessage + DeserializeOwned + 'static> Topic<T> {
    /// A subscription to the topic, with its QoS.
    pub fn subscription(&self, node: &mut RosNode) -> Result<Subscription<T>, RosError> {
        self.subscription_with(node, self.qos())
    }

    /// A subscription to the topic with another QoS (a reader of real sensors'
    /// best-effort samples, a recorder keeping more samples).
    pub fn subscription_with(
        &self,
        node: &mut RosNode,
        qos: Qos,
    ) -> Result<Subscription<T>, RosError> {
        node.subscription::<T>(self.name(), &profile(qos))
    }
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use super::*;

    #[test]
    fn profiles_are_the_stacks() {
        // The profiles the nodes were built with before the registry.
        assert_eq!(
            profile(Qos::CONTROL),
            QosProfile::publisher_default()
                .reliability_reliable(WhenFull::Wait(Duration::from_secs(1)))
                .history(History::KeepLast { depth: 16 })
        );
        assert_eq!(
            profile(Qos::TELEMETRY),
            QosProfile::publisher_default().history(History::KeepLast { depth: 1 })
        );
        assert_eq!(
            profile(Qos::LATCHED),
            QosProfile::publisher_default()
                .durability(DdsDurability::TransientLocal)
                .history(History::KeepLast { depth: 1 })
        );
        assert_eq!(
            profile(Qos::SENSOR_DATA),
            QosProfile::publisher_default()
                .reliability_best_effort()
                .history(History::KeepLast { depth: 1 })
        );
        assert_eq!(
            profile(Qos::WORK),
            QosProfile::publisher_default()
                .reliability_reliable(WhenFull::Wait(Duration::from_secs(1)))
                .durability(DdsDurability::TransientLocal)
                .history(History::KeepLast { depth: 64 })
        );
    }
}
