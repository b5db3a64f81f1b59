//! The MCAP bag reader on arbitrary bytes, as `bag info`, `bag resim` and the
//! readers of recorded trials use it: topics, statistics, metadata (and a trial's
//! metadata record), then every message decoded by its schema name. Each step must
//! give a value or an error, never panic or allocate without bound.
#![no_main]

use bag_tools::AnyMessage;
use libfuzzer_sys::fuzz_target;
use msgs::bag::BagReader;
use simulation::trial::TrialMetadata;

fuzz_target!(|data: &[u8]| {
    let bag = BagReader::from_bytes(data.to_vec());
    let _ = bag.topics();
    let _ = bag.statistics();
    if let Ok(records) = bag.metadata() {
        for record in &records {
            let _ = TrialMetadata::from_entries(&record.entries);
        }
    }
    if let Ok(messages) = bag.messages() {
        for message in messages.take(10_000) {
            let Ok(message) = message else { break };
            let _ = message.offered_qos();
            let _ = AnyMessage::decode(message.schema_name(), message.cdr());
        }
    }
});
