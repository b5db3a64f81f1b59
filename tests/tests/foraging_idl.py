"""The IDL types rosidl generates for the messages the Cyclone DDS peers of the
tests use (our .msg files and ROS 2's), written by hand once, in Python, for
Eclipse Cyclone DDS's binding: the peers are a foreign implementation that
shares nothing with our Rust code, so the wire contract (type names, field
order and sizes) is spelled out here as ROS 2 defines it, and a mismatch with
what our nodes send shows up as a decoding failure in the peers.

Imported by foreign_dds.py, stranger_dds.py and bag_play_subscriber.py (each is
run as a script from this directory, so Python finds this module beside it).
"""
from dataclasses import dataclass

from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import array, float64, int32, uint32, uint64


@dataclass
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32
    nanosec: uint32


@dataclass
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time
    frame_id: str


@dataclass
class Clock(IdlStruct, typename="rosgraph_msgs::msg::dds_::Clock_"):
    clock: Time


@dataclass
class FootBotSensors(IdlStruct, typename="foraging_msgs::msg::dds_::FootBotSensors_"):
    header: Header
    trial: uint64
    light: array[float64, 24]
    proximity: array[float64, 24]
    ground: array[float64, 4]
    lidar: array[float64, 8]


@dataclass
class WheelVelocities(IdlStruct, typename="foraging_msgs::msg::dds_::WheelVelocities_"):
    header: Header
    trial: uint64
    left: float64
    right: float64


def nanos(t: Time) -> int:
    """A stamp in nanoseconds."""
    return t.sec * 1_000_000_000 + t.nanosec
