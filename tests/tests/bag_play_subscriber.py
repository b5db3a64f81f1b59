"""A foreign DDS subscriber (Eclipse Cyclone DDS, Python binding from PyPI) of what
`evolution_node bag play` publishes: /clock and robot 0's sensors, decoded with the
IDL types rosidl generates for our .msg files (written here by hand, nothing of ours).

Usage: python bag_play_subscriber.py DOMAIN SENSORS  (waits for SENSORS sensor
messages, at most 60 s). Prints one line per message received, in the order
received: `clock <stamp ns>` or `sensors <stamp ns> <light[0]>`. Exit status 0 when
the SENSORS messages arrived. Driven by tests/tests/bag_play.rs.
"""
import sys
import time

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

from foraging_idl import Clock, FootBotSensors, nanos


def main() -> int:
    domain, wanted = int(sys.argv[1]), int(sys.argv[2])
    participant = DomainParticipant(domain)
    qos = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.History.KeepAll)
    clock = DataReader(participant, Topic(participant, "rt/clock", Clock), qos=qos)
    sensors = DataReader(participant, Topic(participant, "rt/footbot_0/sensors", FootBotSensors), qos=qos)
    received = 0
    deadline = time.monotonic() + 60
    while received < wanted:
        if time.monotonic() > deadline:
            print(f"only {received} of {wanted} sensor messages", file=sys.stderr)
            return 1
        for sample in clock.take(N=100):
            print(f"clock {nanos(sample.clock)}")
        for sample in sensors.take(N=100):
            assert sample.header.frame_id == "footbot_0/base_link", sample.header
            print(f"sensors {nanos(sample.header.stamp)} {sample.light[0]!r}")
            received += 1
        time.sleep(0.001)
    for sample in clock.take(N=100):
        print(f"clock {nanos(sample.clock)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
