"""A foreign DDS implementation (Eclipse Cyclone DDS, Python binding from PyPI)
talks to our sim_node with nothing of ours: it discovers the ROS 2 topic and type
names, decodes /clock and robot 0's sensors, and drives robot 0 in lockstep by
publishing its wheel commands.

Usage: python foreign_dds.py DOMAIN TICKS  (sim_node --robots 1 --ticks TICKS
running on DOMAIN). Exit status 0 when every check passed. Driven by
tests/tests/foreign_dds.rs.
"""
import sys
import time

from cyclonedds.builtin import BuiltinDataReader, BuiltinTopicDcpsPublication
from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

from foraging_idl import Clock, FootBotSensors, WheelVelocities


def main() -> int:
    domain, ticks = int(sys.argv[1]), int(sys.argv[2])
    participant = DomainParticipant(domain)
    reliable = Qos(
        Policy.Reliability.Reliable(duration(seconds=1)),
        Policy.History.KeepLast(16),
    )
    clock_reader = DataReader(participant, Topic(participant, "rt/clock", Clock), qos=reliable)
    sensors_reader = DataReader(
        participant, Topic(participant, "rt/footbot_0/sensors", FootBotSensors), qos=reliable
    )
    commands = DataWriter(
        participant, Topic(participant, "rt/footbot_0/cmd_wheels", WheelVelocities), qos=reliable
    )

    # Discovery: our topics under their ROS 2 names and DDS type names.
    expected = {
        "rt/clock": "rosgraph_msgs::msg::dds_::Clock_",
        "rt/footbot_0/sensors": "foraging_msgs::msg::dds_::FootBotSensors_",
        "rt/episode/status": "foraging_msgs::msg::dds_::EpisodeStatus_",
    }
    publications = BuiltinDataReader(participant, BuiltinTopicDcpsPublication)
    seen = {}
    deadline = time.monotonic() + 20
    while not all(seen.get(t) == ty for t, ty in expected.items()):
        if time.monotonic() > deadline:
            print(f"not discovered: expected {expected}, seen {seen}", file=sys.stderr)
            return 1
        for sample in publications.take(N=100):
            seen[sample.topic_name] = sample.type_name
        time.sleep(0.01)
    print("discovered", sorted(expected), file=sys.stderr)

    answered, clocks = 0, 0
    deadline = time.monotonic() + 60
    while answered < ticks:
        if time.monotonic() > deadline:
            print(f"only {answered} of {ticks} ticks answered", file=sys.stderr)
            return 1
        clocks += len(clock_reader.take(N=100))
        for reading in sensors_reader.take(N=16):
            assert reading.header.frame_id == "footbot_0/base_link", reading.header
            assert len(reading.light) == 24 and all(0.0 <= v <= 1.0 for v in reading.light)
            # Tick k is stamped k × 0.1 s.
            tick = round((reading.header.stamp.sec * 1e9 + reading.header.stamp.nanosec) / 1e8)
            # Straight ahead at 0.3 m/s: the robot must move.
            commands.write(WheelVelocities(header=reading.header, trial=reading.trial, left=0.3, right=0.3))
            answered = max(answered, tick + 1)
        time.sleep(0.0005)
    clocks += len(clock_reader.take(N=100))
    if clocks == 0:
        print("no /clock message decoded", file=sys.stderr)
        return 1
    print(f"answered {answered} ticks, decoded {clocks} clock messages", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
