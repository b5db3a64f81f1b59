"""A hostile DDS peer (Eclipse Cyclone DDS, Python binding from PyPI): publishes
samples under our topics' ROS 2 type names whose CDR is not that type's, so
that our readers must reject them without crashing or hanging.

For each TOPIC=TYPE given it writes, in rounds, three kinds of payload, each a
struct of its own whose DDS type name is TYPE's:
  * truncated: one byte where the type needs far more;
  * a huge length: a string or sequence length of 0xFFFFFFF0 with nothing after;
  * invalid UTF-8: the first string's bytes are 0xFF 0xFE.
(Each of our types starts with a header, a string or a number; the shapes
below make every one of them undecodable.)

Usage: python malformed_cdr.py DOMAIN SECONDS TOPIC=TYPE...
  e.g. rt/footbot_0/cmd_wheels=foraging_msgs::msg::dds_::WheelVelocities_
Waits (at most 30 s) until every writer has matched a reader, says `all writers matched` on
stderr, then publishes a round every 10 ms for SECONDS. Prints the rounds written; exit status 0 when
every writer matched. Driven by tests/tests/malformed_cdr.rs.
"""
import sys
import time
from dataclasses import dataclass

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import sequence, uint8, uint32
from cyclonedds.pub import DataWriter
from cyclonedds.topic import Topic
from cyclonedds.util import duration


def shapes(type_name):
    """Three struct types named `type_name`, each an undecodable payload."""

    @dataclass
    class Truncated(IdlStruct, typename=type_name):
        byte: uint8

    @dataclass
    class HugeLength(IdlStruct, typename=type_name):
        # A header's stamp (or a string's length, a worker's name...), then a
        # length no sample can hold.
        first: uint32
        second: uint32
        length: uint32

    @dataclass
    class BadUtf8(IdlStruct, typename=type_name):
        # As a header (stamp, frame_id) or a leading string: bytes that are no UTF-8.
        first: uint32
        second: uint32
        text: sequence[uint8]

    return [
        (Truncated, Truncated(byte=7)),
        (HugeLength, HugeLength(first=0xFFFFFFF0, second=0xFFFFFFF0, length=0xFFFFFFF0)),
        (BadUtf8, BadUtf8(first=3, second=0xFFFFFFF0, text=[0xFF, 0xFE, 0xFD, 0x00])),
    ]


def main() -> int:
    domain, seconds = int(sys.argv[1]), float(sys.argv[2])
    specs = [arg.split("=", 1) for arg in sys.argv[3:]]
    # What our readers ask for: reliable, keep last; transient local, as the
    # worker protocol's readers ask for it (volatile readers take it too).
    qos = Qos(
        Policy.Reliability.Reliable(duration(seconds=1)),
        Policy.Durability.TransientLocal,
        Policy.History.KeepLast(16),
    )
    # One participant per shape: the three shapes are different types of the
    # same name, which one participant would refuse on one topic.
    participants = [DomainParticipant(domain) for _ in range(3)]
    writers = []
    for topic_name, type_name in specs:
        for participant, (kind, sample) in zip(participants, shapes(type_name)):
            topic = Topic(participant, topic_name, kind)
            writers.append((topic_name, DataWriter(participant, topic, qos=qos), sample))

    deadline = time.monotonic() + 30
    while not all(w.get_matched_subscriptions() for _, w, _ in writers):
        if time.monotonic() > deadline:
            unmatched = sorted({t for t, w, _ in writers if not w.get_matched_subscriptions()})
            print(f"no reader matched on {unmatched}", file=sys.stderr)
            return 1
        time.sleep(0.01)

    print("all writers matched", file=sys.stderr, flush=True)
    rounds = 0
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        for _, writer, sample in writers:
            writer.write(sample)
        rounds += 1
        time.sleep(0.01)
    print(f"{rounds} rounds of {len(writers)} malformed samples", file=sys.stderr)
    print(rounds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
