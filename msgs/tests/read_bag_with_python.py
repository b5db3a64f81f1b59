#!/usr/bin/env python3
"""Decodes every message of an MCAP bag with two independent readers.

1. `mcap-ros2-support`: decodes with the schemas stored in the bag (what
   Foxglove does);
2. `rosbags`: its typestore of ROS 2 Jazzy types plus the custom types from the
   bag's schemas, i.e. what a rosbag2-based tool sees.

Both must decode every message, agree on topics and counts, and agree with the
bag's statistics. Prints one line per topic; exits non-zero on any failure.

    pip install rosbags mcap mcap-ros2-support
    python3 msgs/tests/read_bag_with_python.py BAG.mcap
"""

import sys
from collections import Counter
from pathlib import Path

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore


def read_with_mcap_ros2(path):
    counts = Counter()
    with open(path, 'rb') as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        assert reader.get_header().profile == 'ros2', reader.get_header().profile
        stats = summary.statistics
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            assert schema.encoding == 'ros2msg' and channel.message_encoding == 'cdr'
            assert 'offered_qos_profiles' in channel.metadata, channel.topic
            assert decoded is not None
            counts[channel.topic] += 1
    assert sum(counts.values()) == stats.message_count, (counts, stats.message_count)
    return counts


def read_with_rosbags(path):
    counts = Counter()
    store = get_typestore(Stores.ROS2_JAZZY)
    with AnyReader([Path(path)], default_typestore=store) as reader:
        for connection, _timestamp, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            assert msg is not None
            qos = connection.ext.offered_qos_profiles
            assert qos, connection.topic
            if connection.topic == '/arena/markers':
                assert qos[0].durability.name == 'TRANSIENT_LOCAL', qos
            counts[connection.topic] += 1
    return counts


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    a = read_with_mcap_ros2(path)
    b = read_with_rosbags(path)
    for topic in sorted(a.keys() | b.keys()):
        print(f'{topic}: mcap-ros2-support {a[topic]}, rosbags {b[topic]}')
    if a != b:
        sys.exit('readers disagree')
    print(f'ok: {sum(a.values())} messages decoded by both readers')


if __name__ == '__main__':
    main()
