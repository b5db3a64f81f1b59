//! The simulator's bag: every topic it publishes and every command it acts on,
//! logged at simulation time so that a re-run writes the same bytes.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use msgs::RosMessage;
use msgs::bag::{BagError, BagOptions, BagWriter, TopicQos};

/// An optional MCAP recording: without a path, recording does nothing.
pub struct Recorder {
    bag: Option<BagWriter<BufWriter<File>>>,
}

impl Recorder {
    /// Records to `path`, or nowhere.
    pub fn create(path: Option<&Path>) -> Result<Recorder, BagError> {
        let bag = path
            .map(|p| BagWriter::create(p, BagOptions::default()))
            .transpose()?;
        Ok(Recorder { bag })
    }

    /// Declares a latched topic before its first message.
    pub fn declare_latched<T: RosMessage>(&mut self, topic: &str) -> Result<(), BagError> {
        match &mut self.bag {
            Some(bag) => bag.declare_topic::<T>(topic, TopicQos::LATCHED),
            None => Ok(()),
        }
    }

    /// Records `msg` on `topic` at `sim_time_ns`.
    pub fn record<T: RosMessage>(
        &mut self,
        topic: &str,
        sim_time_ns: u64,
        msg: &T,
    ) -> Result<(), BagError> {
        match &mut self.bag {
            Some(bag) => bag.write(topic, sim_time_ns, msg),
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
