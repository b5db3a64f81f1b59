//! With feature `ros2`: the bytes `ros2-client` puts on the wire (its publishers
//! are `DataWriterCdr`, i.e. rustdds' `CDRSerializerAdapter`) equal what bags
//! store, so a message recorded in process and one received over DDS are the
//! same bytes. Run with `cargo test -p msgs --features ros2`.
#![cfg(feature = "ros2")]

use crate::common::*;
use msgs::{RosMessage, encode_cdr};
use ros2_client::dds::rustdds::CDRSerializerAdapter;
use ros2_client::dds::rustdds::no_key::SerializerAdapter;

/// Encapsulation header (representation identifier + zero options) and body
/// as rustdds would send them.
fn dds_payload<T: RosMessage + ros2_client::Message>(msg: &T) -> Vec<u8> {
    let id = <CDRSerializerAdapter<T> as SerializerAdapter<T>>::output_encoding();
    let body = <CDRSerializerAdapter<T> as SerializerAdapter<T>>::to_bytes(msg).unwrap();
    [&id.to_bytes()[..], &[0, 0], &body[..]].concat()
}

#[test]
fn ros2_client_publishes_the_bag_bytes() {
    assert_eq!(
        dds_payload(&sensors_sample()),
        encode_cdr(&sensors_sample())
    );
    assert_eq!(dds_payload(&wheels_sample()), encode_cdr(&wheels_sample()));
    assert_eq!(
        dds_payload(&marker_array_sample()),
        encode_cdr(&marker_array_sample())
    );
    assert_eq!(
        dds_payload(&generation_stats_sample()),
        encode_cdr(&generation_stats_sample())
    );
}
