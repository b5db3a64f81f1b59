"""Every message of an MCAP bag as `rosbags` decodes it (its ROS 2 Jazzy typestore,
and the bag's own schemas for the types it lacks, as a rosbag2-based tool does),
one JSON line per message in bag order: {"topic", "log_time", "value"}, where
"value" is the message as a dict of its fields (constants left out), sequences and
arrays as lists, and every float as {"bits": <the IEEE 754 double's bits>} (a
float32 widened to double first, exactly), so that a reader can compare values
bit for bit. Used by tests/tests/rclpy_peers.rs (rclpy → `bag record`).

    python rosbags_values.py BAG.mcap
"""

import dataclasses
import json
import struct
import sys
from pathlib import Path

from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore


def canonical(value):
    if isinstance(value, float):
        return {"bits": struct.unpack("<Q", struct.pack("<d", value))[0]}
    if isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, (bytes, bytearray)):
        return list(value)
    if hasattr(value, "tolist"):  # numpy arrays (and numpy scalars)
        return canonical(value.tolist())
    if isinstance(value, (list, tuple)):
        return [canonical(v) for v in value]
    if dataclasses.is_dataclass(value):
        return {f.name: canonical(getattr(value, f.name)) for f in dataclasses.fields(value)
                if not f.name.startswith("__") and not f.name.isupper()}
    raise TypeError(f"rosbags_values: {type(value)} {value!r}")


def main():
    store = get_typestore(Stores.ROS2_JAZZY)
    with AnyReader([Path(sys.argv[1])], default_typestore=store) as reader:
        for connection, timestamp, raw in reader.messages():
            value = canonical(reader.deserialize(raw, connection.msgtype))
            print(json.dumps({"topic": connection.topic, "log_time": timestamp, "value": value}))


if __name__ == "__main__":
    main()
