"""A stranger on the domain: an Eclipse Cyclone DDS participant (Python binding
from PyPI) without DDS Security credentials tries to see the robots' topics and
to drive robot 0 (tests/tests/security.rs).

Until SIGTERM (or SECONDS at most) it lists every publication discovery shows
it, reads robot 0's sensors and /clock, and floods robot 0's cmd_wheels with a
command a free-running simulator would act on (stamp 0, no frame) and no
controller of ours sends: left LEFT, right RIGHT m/s. A simulator that acts on
one writes it to its trace.

Usage: python stranger_dds.py DOMAIN SECONDS ROBOT LEFT RIGHT. Prints one JSON line:
the topic names of other participants' publications discovered, the counts of
readings and clock messages received and of commands written, and whether its
sensors reader ever matched a writer (only a simulator publishes sensors).
"""
import json
import signal
import sys
import time

from cyclonedds.builtin import BuiltinDataReader, BuiltinTopicDcpsPublication
from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

from foraging_idl import Clock, FootBotSensors, Header, Time, WheelVelocities


def main() -> int:
    domain, seconds, robot = int(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
    left, right = float(sys.argv[4]), float(sys.argv[5])
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(True))
    participant = DomainParticipant(domain)
    reliable = Qos(
        Policy.Reliability.Reliable(duration(seconds=1)),
        Policy.History.KeepLast(16),
    )
    clock_reader = DataReader(participant, Topic(participant, "rt/clock", Clock), qos=reliable)
    sensors_reader = DataReader(
        participant, Topic(participant, f"rt/footbot_{robot}/sensors", FootBotSensors), qos=reliable
    )
    commands = DataWriter(
        participant, Topic(participant, f"rt/footbot_{robot}/cmd_wheels", WheelVelocities), qos=reliable
    )
    publications = BuiltinDataReader(participant, BuiltinTopicDcpsPublication)
    command = WheelVelocities(
        # Trial 0, the free-running simulator's (its default episode seed): a
        # stranger can read it off the sensors.
        header=Header(stamp=Time(sec=0, nanosec=0), frame_id=""), trial=0, left=left, right=right)
    own = str(participant.guid)

    topics, readings, clocks, written, matched = set(), 0, 0, 0, False
    deadline = time.monotonic() + seconds
    while not stop and time.monotonic() < deadline:
        for sample in publications.take(N=100):
            if str(sample.participant_key) != own and sample.topic_name:
                topics.add(sample.topic_name)
        clocks += len(clock_reader.take(N=100))
        readings += len(sensors_reader.take(N=100))
        commands.write(command)
        written += 1
        matched = matched or len(sensors_reader.get_matched_publications()) > 0
        time.sleep(0.002)
    print(json.dumps({
        "topics": sorted(topics),
        "readings": readings,
        "clocks": clocks,
        "written": written,
        "matched": matched,
    }), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
