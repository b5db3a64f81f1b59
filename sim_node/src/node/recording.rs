//! The simulator's bag: every topic it publishes and every command it acts on,
//! logged at simulation time so that a re-run writes the same bytes; the same
//! [`TrialRecorder`] an in-process trial records with.

use std::path::Path;

use msgs::bag::BagError;

use simulation::trial::{TopicNames, TrialMessage, TrialMetadata, TrialRecorder};

/// Name of the metadata record that says why a trial ended before its last tick
/// (written only then, after the messages): `state` (`aborted`), `tick` (the
/// tick it ended at; the bag holds every message up to it) and `reason` (the
/// error, e.g. which robot's controller fell silent).
pub const TRIAL_END_METADATA: &str = "trial_end";

/// An optional MCAP recording: without a path, recording does nothing.
pub struct Recorder {
    bag: Option<TrialRecorder>,
}

impl Recorder {
    /// Records the topics `names` to `path` (with `metadata` first), or nowhere.
    pub fn create(
        path: Option<&Path>,
        names: TopicNames,
        metadata: &TrialMetadata,
    ) -> Result<Recorder, BagError> {
        let bag = path
            .map(|p| TrialRecorder::create(p, names, Some(metadata)))
            .transpose()?;
        Ok(Recorder { bag })
    }

    /// Records `message` at `sim_time_ns`.
    pub fn record(&mut self, sim_time_ns: u64, message: &TrialMessage) -> Result<(), BagError> {
        match &mut self.bag {
            Some(bag) => bag.record(sim_time_ns, message),
            None => Ok(()),
        }
    }

    /// Writes a metadata record `name` (after the messages so far).
    pub fn add_metadata(
        &mut self,
        name: &str,
        entries: std::collections::BTreeMap<String, String>,
    ) -> Result<(), BagError> {
        match &mut self.bag {
            Some(bag) => bag.add_metadata(name, entries),
            None => Ok(()),
        }
    }

    /// Writes the bag's summary and closes it.
    pub fn finish(self) -> Result<(), BagError> {
        match self.bag {
            Some(bag) => bag.finish().map(drop),
            None => Ok(()),
        }
    }
}
