//! Which remote readers and writers match the node's own: the part of a ROS 2
//! spinner our nodes need, without ros2-client's.
//!
//! ros2-client 0.12's `Spinner::spin` always subscribes to `/clock` with the type
//! `builtin_interfaces/msg/Time` (rosgraph_msgs/msg/Clock is the right one), so
//! every node running it puts a second type on `/clock`, and `ros2 bag record`
//! then skips the topic. Our nodes therefore do not run that spinner: they
//! keep the matched endpoints themselves from the DDS participant's status
//! events, which is all the spinner did for them. (Nor do they offer the six
//! parameter services, which the spinner serves: our nodes take their
//! parameters from the command line only.)

use std::collections::{BTreeMap, BTreeSet};
use std::sync::{Arc, Mutex, PoisonError};

use futures::StreamExt;
use ros2_client::dds::rustdds::{
    DomainParticipant, DomainParticipantStatusEvent, GUID, StatusEvented,
};

/// Remote endpoints matched with each local one, by GUID.
#[derive(Debug, Default)]
struct Table {
    writers_to_readers: BTreeMap<GUID, BTreeSet<GUID>>,
    readers_to_writers: BTreeMap<GUID, BTreeSet<GUID>>,
}

/// The matches of a participant's endpoints, shared between the node and the
/// task that follows the participant's events ([`Matches::follow`]).
#[derive(Debug, Clone, Default)]
pub struct Matches {
    table: Arc<Mutex<Table>>,
}

impl Matches {
    /// Remote readers matched with the local writer `writer`.
    pub fn readers_of(&self, writer: GUID) -> usize {
        self.lock()
            .writers_to_readers
            .get(&writer)
            .map_or(0, BTreeSet::len)
    }

    /// Remote writers matched with the local reader `reader`.
    pub fn writers_of(&self, reader: GUID) -> usize {
        self.lock()
            .readers_to_writers
            .get(&reader)
            .map_or(0, BTreeSet::len)
    }

    /// Applies one status event of the participant.
    pub fn apply(&self, event: &DomainParticipantStatusEvent) {
        let mut table = self.lock();
        match event {
            DomainParticipantStatusEvent::RemoteReaderMatched {
                local_writer,
                remote_reader,
            } => {
                table
                    .writers_to_readers
                    .entry(*local_writer)
                    .or_default()
                    .insert(*remote_reader);
            }
            DomainParticipantStatusEvent::RemoteWriterMatched {
                local_reader,
                remote_writer,
            } => {
                table
                    .readers_to_writers
                    .entry(*local_reader)
                    .or_default()
                    .insert(*remote_writer);
            }
            DomainParticipantStatusEvent::ReaderLost { guid, .. } => {
                for readers in table.writers_to_readers.values_mut() {
                    readers.remove(guid);
                }
            }
            DomainParticipantStatusEvent::WriterLost { guid, .. } => {
                for writers in table.readers_to_writers.values_mut() {
                    writers.remove(guid);
                }
            }
            DomainParticipantStatusEvent::ParticipantLost { id, .. } => {
                let gone = |g: &GUID| g.prefix == *id;
                for readers in table.writers_to_readers.values_mut() {
                    readers.retain(|g| !gone(g));
                }
                for writers in table.readers_to_writers.values_mut() {
                    writers.retain(|g| !gone(g));
                }
            }
            _ => {}
        }
    }

    /// Applies the status events of `participant` until it is dropped (then the
    /// stream ends) or the task is cancelled.
    pub async fn follow(self, participant: DomainParticipant) {
        let listener = participant.status_listener();
        drop(participant);
        let mut events = listener.as_async_status_stream();
        while let Some(event) = events.next().await {
            self.apply(&event);
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Table> {
        // A panic while holding the lock leaves a consistent table (each
        // update is one insert or removal): go on with it.
        self.table.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ros2_client::dds::rustdds::LostReason;

    /// Entity `entity` of participant `participant`.
    fn guid(participant: u8, entity: u8) -> GUID {
        let mut bytes = [participant; 16];
        bytes[12..].copy_from_slice(&[0, 0, entity, 0x03]);
        GUID::from_bytes(bytes)
    }

    #[test]
    fn matches_come_and_go_with_remote_endpoints_and_participants() {
        let matches = Matches::default();
        let (writer, reader) = (guid(1, 1), guid(1, 2));
        let (remote_a, remote_b) = (guid(2, 1), guid(3, 1));
        for remote_reader in [remote_a, remote_b, remote_a] {
            matches.apply(&DomainParticipantStatusEvent::RemoteReaderMatched {
                local_writer: writer,
                remote_reader,
            });
        }
        matches.apply(&DomainParticipantStatusEvent::RemoteWriterMatched {
            local_reader: reader,
            remote_writer: remote_b,
        });
        assert_eq!(
            (matches.readers_of(writer), matches.writers_of(reader)),
            (2, 1)
        );
        assert_eq!(matches.readers_of(reader), 0);
        matches.apply(&DomainParticipantStatusEvent::ReaderLost {
            guid: remote_a,
            reason: LostReason::Disposed,
        });
        assert_eq!(matches.readers_of(writer), 1);
        matches.apply(&DomainParticipantStatusEvent::ParticipantLost {
            id: remote_b.prefix,
            reason: LostReason::Disposed,
        });
        assert_eq!(
            (matches.readers_of(writer), matches.writers_of(reader)),
            (0, 0)
        );
    }
}
