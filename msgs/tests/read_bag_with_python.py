#!/usr/bin/env python3
"""Decodes every message of an MCAP bag with two independent readers.

1. `mcap-ros2-support`: decodes with the schemas stored in the bag (what
   Foxglove does);
2. `rosbags`: its typestore of ROS 2 Jazzy types plus the custom types from the
   bag's schemas, i.e. what a rosbag2-based tool sees.

Both must decode every message to the same values (compared field by field,
floats bit for bit), agree with the bag's statistics, and see the QoS metadata;
the bag must name the software that wrote it (header `library`, metadata
`software`). Prints one line per topic; exits non-zero on any failure.

    pip install rosbags mcap mcap-ros2-support
    python3 msgs/tests/read_bag_with_python.py BAG.mcap
"""

import dataclasses
import struct
import sys
from collections import Counter
from pathlib import Path

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore


def flatten(value):
    """The message's primitive values in definition order; floats as bit patterns."""
    if isinstance(value, float):
        return [struct.pack('<d', value)]
    if isinstance(value, (bool, int, str)):
        return [value]
    if isinstance(value, (bytes, bytearray)):
        return [len(value)] + list(value)
    if hasattr(value, 'tolist'):  # numpy array (rosbags)
        return flatten(value.tolist())
    if isinstance(value, (list, tuple)):
        return [len(value)] + [x for item in value for x in flatten(item)]
    if dataclasses.is_dataclass(value):  # rosbags message; skip __msgtype__ and constants
        names = [
            f.name
            for f in dataclasses.fields(value)
            if not f.name.startswith('__') and not f.name.isupper()
        ]
    else:  # mcap-ros2-support message
        names = value.__slots__
    return [x for name in names for x in flatten(getattr(value, name))]


def read_with_mcap_ros2(path):
    counts = Counter()
    values = []
    with open(path, 'rb') as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        header = reader.get_header()
        assert header.profile == 'ros2', header.profile
        # Every bag names the software that wrote it, in the header and in a metadata record.
        software = [m.metadata for m in reader.iter_metadata() if m.name == 'software']
        assert len(software) == 1, software
        assert set(software[0]) == {'name', 'version', 'commit'}, software
        assert header.library.startswith(f"foraging {software[0]['version']}; "), header.library
        stats = summary.statistics
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            assert schema.encoding == 'ros2msg' and channel.message_encoding == 'cdr'
            assert 'offered_qos_profiles' in channel.metadata, channel.topic
            values.append((channel.topic, message.log_time, flatten(decoded)))
            counts[channel.topic] += 1
    assert sum(counts.values()) == stats.message_count, (counts, stats.message_count)
    return counts, values


def read_with_rosbags(path):
    counts = Counter()
    values = []
    store = get_typestore(Stores.ROS2_JAZZY)
    with AnyReader([Path(path)], default_typestore=store) as reader:
        for connection, timestamp, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            values.append((connection.topic, timestamp, flatten(msg)))
            qos = connection.ext.offered_qos_profiles
            assert qos, connection.topic
            if connection.topic == '/arena/markers':
                assert qos[0].durability.name == 'TRANSIENT_LOCAL', qos
            counts[connection.topic] += 1
    return counts, values


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    a, values_a = read_with_mcap_ros2(path)
    b, values_b = read_with_rosbags(path)
    for topic in sorted(a.keys() | b.keys()):
        print(f'{topic}: mcap-ros2-support {a[topic]}, rosbags {b[topic]}')
    if a != b:
        sys.exit('readers disagree on topics or counts')
    key = lambda v: (v[1], v[0])  # noqa: E731  (log time, topic): both readers' orders
    for va, vb in zip(sorted(values_a, key=key), sorted(values_b, key=key), strict=True):
        if va != vb:
            sys.exit(f'readers decode {va[0]} at {va[1]} differently')
    print(f'ok: {sum(a.values())} messages decoded by both readers')


if __name__ == '__main__':
    main()
