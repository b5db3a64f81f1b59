"""A real ROS 2 client library on the other end: rclpy (Jazzy or Kilted, from PyPI's
`ros-<distro>-rclpy[fastrtps]` wheels: rcl, rmw_fastrtps_cpp, Fast DDS) meets our
free-running sim_node and controllers with nothing of ours.

Usage: python rclpy_peer.py EXPECTED.json OUT.txt SECONDS
       python rclpy_peer.py observe EXPECTED.json   (an observer alone: see observe())
       python rclpy_peer.py listen EXPECTED.json OUT.txt SECONDS   (a bag's listener: see listen())

EXPECTED.json (written by tests/tests/rclpy_peers.rs from the registry
`msgs::topics`): {"nodes": [[name, namespace], ...], "endpoints": [{"topic", "type",
"kind": "publisher"|"subscription", "node", "namespace", "reliability",
"durability"}, ...], "twist_topic": ..., "twist": [linear.x, angular.z],
"subscribe": [[topic, type], ...]}.

It checks, and fails (exit status 1, saying what) unless:
- Graph: every expected node is listed, every topic of our nodes has exactly the
  expected ROS type (one type per topic), every expected endpoint is there with
  the expected reliability and durability, and our nodes have no endpoint the
  registry does not name (besides rcl's own /rosout and /parameter_events).
  History depth is not part of DDS discovery: rmw reports it as UNKNOWN/0, so it
  is not checked here (bags carry it, tests/tests/bags.rs).
- Messages: it subscribes to each "subscribe" topic with the rclpy type and writes
  one line per message received to OUT.txt: `<topic> <hex of rclpy's own CDR
  serialization of the decoded message>`; the Rust test compares them with the
  trial's bag, byte for byte.
- Commands: it publishes the Twist on twist_topic every 20 ms (teleop).
- Time: a second node with use_sim_time=True must follow /clock: its clock reads
  one of the /clock stamps received, never system time, and goes forward.
Runs for SECONDS, or until the simulator's endpoints disappear (episode over).
"""
import importlib
import json
import struct
import sys
import time

import numpy as np
import rclpy
from rclpy.duration import Duration
from rclpy.parameter import Parameter
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy)
from rclpy.serialization import serialize_message
from rosidl_parser.definition import (AbstractNestedType, AbstractSequence, AbstractString, Array,
                                      BasicType, NamespacedType)

RCL_TOPICS = {"/rosout", "/parameter_events"}
RELIABILITY = {ReliabilityPolicy.RELIABLE: "reliable", ReliabilityPolicy.BEST_EFFORT: "best_effort"}
DURABILITY = {DurabilityPolicy.VOLATILE: "volatile", DurabilityPolicy.TRANSIENT_LOCAL: "transient_local"}


def get_message(type_name):
    """The rclpy class of `package/msg/Name`."""
    package, _, name = type_name.split("/")
    return getattr(importlib.import_module(f"{package}.msg"), name)


def graph_problems(node, expected):
    """What of the expected graph rclpy does not see (empty when all is there)."""
    problems = []
    nodes = set(node.get_node_names_and_namespaces())
    for name, namespace in expected["nodes"]:
        if (name, namespace) not in nodes:
            problems.append(f"node {namespace.rstrip('/')}/{name} not listed (listed: {sorted(nodes)})")
    types = dict(node.get_topic_names_and_types())
    ours = {(n, ns) for n, ns in expected["nodes"]}
    wanted = {}
    for e in expected["endpoints"]:
        wanted.setdefault(e["topic"], set()).add(
            (e["kind"], e["node"], e["namespace"], e["type"], e["reliability"], e["durability"]))
    for topic, endpoints in wanted.items():
        want_types = sorted({e[3] for e in endpoints})
        if types.get(topic) != want_types:
            problems.append(f"{topic}: types {types.get(topic)}, expected {want_types}")
    for topic in types:
        if topic in RCL_TOPICS:
            continue
        seen = set()
        for kind, infos in (("publisher", node.get_publishers_info_by_topic(topic)),
                            ("subscription", node.get_subscriptions_info_by_topic(topic))):
            for info in infos:
                if (info.node_name, info.node_namespace) not in ours:
                    continue
                seen.add((kind, info.node_name, info.node_namespace, info.topic_type,
                          RELIABILITY.get(info.qos_profile.reliability, str(info.qos_profile.reliability)),
                          DURABILITY.get(info.qos_profile.durability, str(info.qos_profile.durability))))
        want = wanted.get(topic, set())
        for missing in sorted(want - seen):
            problems.append(f"{topic}: no {missing} (seen {sorted(seen)})")
        for extra in sorted(seen - want):
            problems.append(f"{topic}: unexpected endpoint {extra}")
    return problems


def observe(expected_path) -> int:
    """An observer alone (RViz, Foxglove, a logger): with no controller connected, a
    free-running sim_node must still serve each "subscribe" topic: the latched
    markers once, the others again and again (the initial state, at time 0)."""
    expected = json.load(open(expected_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_observer")
    counts = {}
    stamps = set()

    def counter(topic):
        def callback(msg):
            counts[topic] = counts.get(topic, 0) + 1
            if topic.endswith("/clock"):
                stamps.add(msg.clock.sec * 10**9 + msg.clock.nanosec)
        return callback

    subscriptions = []
    for topic, type_name, durability in expected["subscribe"]:
        qos = subscription_qos(durability, HistoryPolicy.KEEP_LAST)
        subscriptions.append(node.create_subscription(get_message(type_name), topic, counter(topic), qos))
    wanted = {t: (1 if d == "transient_local" else 3) for t, _, d in expected["subscribe"]}
    deadline = time.monotonic() + 30
    while any(counts.get(t, 0) < n for t, n in wanted.items()):
        if time.monotonic() > deadline:
            print(f"observer: received {counts}, wanted {wanted}", file=sys.stderr)
            return 1
        rclpy.spin_once(node, timeout_sec=0.05)
    if stamps != {0}:
        print(f"observer: /clock stamps {sorted(stamps)} while waiting, not 0", file=sys.stderr)
        return 1
    print(f"observer received {counts}", file=sys.stderr)
    rclpy.shutdown()
    return 0


def subscription_qos(durability, history=HistoryPolicy.KEEP_ALL):
    """Reliable, with the topic's durability: what our publishers offer."""
    return QoSProfile(
        history=history, depth=10, reliability=ReliabilityPolicy.RELIABLE,
        durability=(DurabilityPolicy.TRANSIENT_LOCAL if durability == "transient_local"
                    else DurabilityPolicy.VOLATILE))


# Bytes of rosidl's basic types in CDR, which XCDR1 (rmw_fastrtps' encapsulation
# 00 01, CDR_LE) also aligns them to.
BASIC_SIZES = {"boolean": 1, "octet": 1, "char": 1, "int8": 1, "uint8": 1, "int16": 2,
               "uint16": 2, "wchar": 2, "int32": 4, "uint32": 4, "float": 4, "int64": 8,
               "uint64": 8, "double": 8}


def padding(msg):
    """The alignment padding of `msg`'s CDR (XCDR1): (start, end) byte ranges of
    the payload (after the 4-byte encapsulation header), and the payload's length.

    Walks the message as rosidl's Python type support describes it (SLOT_TYPES),
    which is how rmw_fastrtps' Fast CDR lays it out; fails on a type it does not
    know (wide strings, long double) rather than guess."""
    gaps = []

    def align(offset, size):
        pad = -offset % size
        if pad:
            gaps.append((offset, offset + pad))
        return offset + pad

    def walk(value, slot, offset):
        if isinstance(slot, BasicType):
            size = BASIC_SIZES[slot.typename]
            return align(offset, size) + size
        if isinstance(slot, AbstractString):
            return align(offset, 4) + 4 + len(value.encode("utf-8")) + 1
        if isinstance(slot, NamespacedType):
            return walk_message(value, offset)
        if isinstance(slot, AbstractNestedType):
            if isinstance(slot, AbstractSequence):
                offset = align(offset, 4) + 4
            elif not isinstance(slot, Array):
                raise TypeError(f"padding: unknown slot type {slot!r}")
            for item in value:
                offset = walk(item, slot.value_type, offset)
            return offset
        raise TypeError(f"padding: unknown slot type {slot!r}")

    def walk_message(value, offset):
        names = value.get_fields_and_field_types().keys()
        for name, slot in zip(names, type(value).SLOT_TYPES, strict=True):
            offset = walk(getattr(value, name), slot, offset)
        return offset

    return gaps, walk_message(msg, 0)


def serialized(msg):
    """rclpy's CDR of `msg`, its alignment padding set to 0, and the number of
    padding bytes that were not 0.

    Fast CDR (rmw_serialize) skips padding without writing it, so those bytes hold
    whatever the freshly allocated buffer held: now and then heap garbage (seen:
    ASCII of an earlier message's hex line). They carry no value; our writer, and
    the bag, have 0 there. Every other byte is rclpy's, compared as is; the layout
    must span exactly rclpy's bytes, or this fails."""
    data = bytearray(serialize_message(msg))
    gaps, length = padding(msg)
    if len(data) != 4 + length:
        raise ValueError(f"padding: {type(msg).__name__} laid out as {length} bytes "
                         f"after the header, rclpy serialized {len(data) - 4}")
    dirty = 0
    for start, end in gaps:
        dirty += sum(1 for b in data[4 + start:4 + end] if b)
        data[4 + start:4 + end] = bytes(end - start)
    return bytes(data), dirty


def listen(expected_path, out_path, seconds) -> int:
    """A subscriber of some of a bag's topics (`bag play` onto it): writes each
    message received as `<topic> <hex of rclpy's CDR, padding 0>` (see serialized());
    ends 3 s after the last one, or after SECONDS. On stderr: per topic, how many
    were heard and when, and in how many rclpy's padding was not 0."""
    expected = json.load(open(expected_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_listener")
    out = open(out_path, "w")
    last = [None]
    heard = {}  # topic: [count, first, last] (monotonic times)
    dirty = {}  # topic: [messages, bytes] of padding rclpy left not 0

    def writer(topic):
        def callback(msg):
            data, garbage = serialized(msg)
            out.write(f"{topic} {data.hex()}\n")
            if garbage:
                counts = dirty.setdefault(topic, [0, 0])
                counts[0] += 1
                counts[1] += garbage
            last[0] = now = time.monotonic()
            seen = heard.setdefault(topic, [0, now, now])
            seen[0] += 1
            seen[2] = now
        return callback

    subscriptions = [node.create_subscription(get_message(t), topic, writer(topic), subscription_qos(d))
                     for topic, t, d in expected["subscribe"]]
    # Up and idle before the player starts (the test waits for this line), so that
    # discovery on this side keeps pace with the player's.
    for _ in range(50):
        rclpy.spin_once(node, timeout_sec=0.02)
    print("listening", flush=True)
    started = time.monotonic()
    while time.monotonic() - started < seconds:
        rclpy.spin_once(node, timeout_sec=0.02)
        if last[0] is not None and time.monotonic() - last[0] > 3:
            break
    out.close()
    print(f"listener: {len(subscriptions)} subscriptions, last message "
          f"{'never' if last[0] is None else f'{last[0] - started:.1f} s in'}; heard (count, "
          f"first and last s in) " + ", ".join(f"{t} ({n}, {a - started:.2f}, {b - started:.2f})"
                                              for t, (n, a, b) in sorted(heard.items()))
          + "; padding rclpy left not 0, set to 0 (messages, bytes): "
          + (", ".join(f"{t} ({m}, {b})" for t, (m, b) in sorted(dirty.items())) or "none"),
          file=sys.stderr)
    rclpy.shutdown()
    return 0


# --- The 60-8-2 network in numpy (controller/src/network.rs, MODEL.md §6) ---

INPUTS, HIDDEN, OUTPUTS = 60, 8, 2

# libm's exp (the `libm` crate, a port of FreeBSD msun's e_exp.c), which the Rust
# sigmoid calls rather than the platform's exp, to the bit: the same constants, the
# same operations in the same order (numpy's float64 ufuncs round each one as Rust's
# f64 does, and neither fuses a multiply-add).
HALF = np.array([0.5, -0.5])
LN2HI = 6.93147180369123816490e-01
LN2LO = 1.90821492927058770002e-10
INVLN2 = 1.44269504088896338700e+00
P1 = 1.66666666666666019037e-01
P2 = -2.77777777770155933842e-03
P3 = 6.61375632143793436117e-05
P4 = -1.65339022054652515390e-06
P5 = 4.13813679705723846039e-08


def libm_exp(x):
    """libm::exp of each element of the float64 array `x`, branch for branch.

    Differs from libm only where libm's result is subnormal (x < -708.39: numpy's
    ldexp rounds once where libm's scalbn multiplies twice); σ never sees that, as
    1 + such a value is exactly 1. NaN, overflow and underflow as libm."""
    x = np.asarray(x, dtype=np.float64)
    hx = (x.view(np.uint64) >> np.uint64(32)).astype(np.int64)
    sign = hx >> 31
    hx &= 0x7FFFFFFF
    reduced = hx > 0x3FD62E42                      # |x| > 0.5 ln2
    k = np.where(hx >= 0x3FF0A2B2,                 # |x| >= 1.5 ln2
                 np.trunc(INVLN2 * x + HALF[sign]), (1 - 2 * sign).astype(np.float64))
    k = np.where(reduced, k, 0.0)
    hi = np.where(reduced, x - k * LN2HI, x)
    lo = np.where(reduced, k * LN2LO, 0.0)
    r = np.where(reduced, hi - lo, x)
    xx = r * r
    c = r - xx * (P1 + xx * (P2 + xx * (P3 + xx * (P4 + xx * P5))))
    y = 1.0 + (r * c / (2.0 - c) - lo + hi)
    y = np.where(k == 0, y, np.ldexp(y, k.astype(np.int64)))
    y = np.where(hx <= 0x3E300000, 1.0 + x, y)     # |x| <= 2^-28
    y = np.where(x > 709.782712893383973096, np.inf, y)
    y = np.where(x < -745.13321910194110842, 0.0, y)
    return np.where(np.isnan(x), x, y)


def sigmoid(a, exp=libm_exp):
    return 1.0 / (1.0 + exp(-a))


class Network:
    """A 60-8-2 network of a genome's 506 genes: hidden weights 8 rows of 60, hidden
    biases, output weights 2 rows of 8, output biases. Each unit's sum starts at its
    bias and adds weight × input in index order (as network.rs's `layer`, not a BLAS
    dot product, whose order is its own)."""

    def __init__(self, genes):
        genes = np.asarray(genes, dtype=np.float64)
        assert genes.shape == (HIDDEN * INPUTS + HIDDEN + OUTPUTS * HIDDEN + OUTPUTS,)
        at = HIDDEN * INPUTS
        self.hidden_w = genes[:at].reshape(HIDDEN, INPUTS)
        self.hidden_b = genes[at:at + HIDDEN]
        at += HIDDEN
        self.output_w = genes[at:at + OUTPUTS * HIDDEN].reshape(OUTPUTS, HIDDEN)
        self.output_b = genes[at + OUTPUTS * HIDDEN:]

    @staticmethod
    def layer(weights, biases, values, exp):
        sums = biases.copy()
        for i in range(values.shape[0]):
            sums = sums + weights[:, i] * values[i]
        return sigmoid(sums, exp)

    def outputs(self, inputs, exp=libm_exp):
        hidden = self.layer(self.hidden_w, self.hidden_b, inputs, exp)
        return self.layer(self.output_w, self.output_b, hidden, exp)


def bits(value):
    return struct.unpack("<Q", struct.pack("<d", value))[0]


def control(config_path, out_path, seconds) -> int:
    """The lockstep controller of one robot, in rclpy and numpy: answers every
    reading on config["sensors"] with the network's WheelVelocities on
    config["commands"] (stamp, frame and trial of the reading; right = output 0,
    left = output 1, × 1 m/s), as controller_node does. It also subscribes to
    config["subscribe"] (our foraging_msgs and /tf among them) and writes every
    message received, its own sensors included, as listen() does; its own commands
    are written too, as published. Ends when the simulator has left, or after SECONDS.

    On stderr: how many readings were answered, and at how many hidden units, output
    units and outputs numpy's own np.exp in σ (instead of libm_exp) would have given
    other bits on the same inputs; the answer published always uses libm_exp."""
    config = json.load(open(config_path))
    genes = [struct.unpack("<d", struct.pack("<Q", g))[0] for g in config["genome_bits"]]
    network = Network(genes)
    FootBotSensors = get_message("foraging_msgs/msg/FootBotSensors")
    WheelVelocities = get_message("foraging_msgs/msg/WheelVelocities")
    rclpy.init()
    node = rclpy.create_node("rclpy_controller", namespace=config["namespace"])
    out = open(out_path, "w")
    answered = [0]
    np_differs = []   # (tick index, output, libm bits, np.exp bits)
    units_differ = [0, 0]  # hidden and output units whose σ differs with np.exp
    control_qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=config["depth"],
                             reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.VOLATILE)
    commands = node.create_publisher(WheelVelocities, config["commands"], control_qos)

    def answer(reading):
        inputs = np.concatenate([np.asarray(reading.light), np.asarray(reading.proximity),
                                 np.asarray(reading.ground), np.asarray(reading.lidar)])
        outputs = network.outputs(inputs)
        # The same reading through np.exp (glibc's exp or numpy's SIMD one): measured.
        hidden = Network.layer(network.hidden_w, network.hidden_b, inputs, libm_exp)
        hidden_np = Network.layer(network.hidden_w, network.hidden_b, inputs, np.exp)
        units_differ[0] += int(np.sum(hidden.view(np.uint64) != hidden_np.view(np.uint64)))
        outputs_np = network.outputs(inputs, np.exp)
        units_differ[1] += int(np.sum(
            Network.layer(network.output_w, network.output_b, hidden, libm_exp).view(np.uint64)
            != Network.layer(network.output_w, network.output_b, hidden, np.exp).view(np.uint64)))
        for k in range(OUTPUTS):
            if bits(outputs[k]) != bits(outputs_np[k]):
                np_differs.append((answered[0], k, bits(outputs[k]), bits(outputs_np[k])))
        command = WheelVelocities()
        command.header = reading.header
        command.trial = reading.trial
        command.right = float(outputs[0]) * 1.0
        command.left = float(outputs[1]) * 1.0
        commands.publish(command)
        out.write(f"{config['commands']} {serialized(command)[0].hex()}\n")
        answered[0] += 1

    def writer(topic, then=None):
        def callback(msg):
            out.write(f"{topic} {serialized(msg)[0].hex()}\n")
            if then:
                then(msg)
        return callback

    # The listening subscriptions first, matched with their publishers, and only then
    # the controller's own: the simulator starts once it sees those, so by then it
    # has seen these too (announced before them), and sends them its first messages.
    subscriptions = [node.create_subscription(get_message(type_name), topic, writer(topic),
                                              subscription_qos(durability))
                     for topic, type_name, durability in config["subscribe"]]
    deadline = time.monotonic() + 60
    while any(s.get_publisher_count() == 0 for s in subscriptions):
        if time.monotonic() > deadline:
            print("rclpy controller: no publisher of " + ", ".join(
                s.topic_name for s in subscriptions if s.get_publisher_count() == 0), file=sys.stderr)
            return 1
        rclpy.spin_once(node, timeout_sec=0.02)
    subscriptions.append(node.create_subscription(FootBotSensors, config["sensors"],
                                                  writer(config["sensors"], answer), control_qos))
    started = time.monotonic()
    sim_seen = False
    last_check = 0.0
    while time.monotonic() - started < seconds:
        rclpy.spin_once(node, timeout_sec=0.01)
        now = time.monotonic()
        if now - last_check > 0.2:
            last_check = now
            present = ("sim_node", "/") in set(node.get_node_names_and_namespaces())
            sim_seen |= present
            if sim_seen and not present:
                break
    for _ in range(50):
        rclpy.spin_once(node, timeout_sec=0.002)
    out.close()
    print(f"rclpy controller: {answered[0]} readings answered; with np.exp in σ instead of "
          f"libm's exp, {units_differ[0]} of {answered[0] * HIDDEN} hidden and {units_differ[1]} "
          f"of {answered[0] * OUTPUTS} output units (same inputs) would differ, and the "
          f"network's outputs at {len(np_differs)} of {answered[0] * OUTPUTS}"
          + (f"; the first: tick {np_differs[0][0]} output {np_differs[0][1]}: libm "
             f"{np_differs[0][2]:016x}, np.exp {np_differs[0][3]:016x}" if np_differs else ""),
          file=sys.stderr)
    rclpy.shutdown()
    return 0 if answered[0] > 0 else 1


def publish(config_path) -> int:
    """Publishes, once the recorder is matched on every topic, the messages of
    config["messages"] ([topic, type, durability, [message as a dict, ...]]), in
    order, waits until every one is acknowledged, then publishes config["last"]
    (the episode's final status, which stops `bag record --until-finished`) and
    waits for its acknowledgement too. Writes nothing: the Rust test knows the
    values, and reads them back from the bag."""
    config = json.load(open(config_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_publisher")
    publishers = []
    for topic, type_name, durability, messages in config["messages"] + [config["last"]]:
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=max(len(messages), 1),
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=(DurabilityPolicy.TRANSIENT_LOCAL if durability == "transient_local"
                                     else DurabilityPolicy.VOLATILE))
        Type = get_message(type_name)
        publishers.append((node.create_publisher(Type, topic, qos),
                           [from_dict(Type, m) for m in messages], topic))
    deadline = time.monotonic() + 60
    while any(p.get_subscription_count() == 0 for p, _, _ in publishers):
        if time.monotonic() > deadline:
            print("publisher: no recorder on " + ", ".join(t for p, _, t in publishers
                                                          if p.get_subscription_count() == 0),
                  file=sys.stderr)
            return 1
        rclpy.spin_once(node, timeout_sec=0.05)
    # Matched both ways: give the recorder's side of discovery a moment as well.
    for _ in range(25):
        rclpy.spin_once(node, timeout_sec=0.02)
    *data, last = publishers
    for publisher, messages, topic in data:
        for message in messages:
            publisher.publish(message)
    for publisher, _, topic in data:
        if not publisher.wait_for_all_acked(Duration(seconds=30)):
            print(f"publisher: {topic} not acknowledged", file=sys.stderr)
            return 1
    publisher, messages, topic = last
    for message in messages:
        publisher.publish(message)
    ok = publisher.wait_for_all_acked(Duration(seconds=30))
    for _ in range(25):
        rclpy.spin_once(node, timeout_sec=0.02)
    count = sum(len(m) for _, m, _ in publishers)
    print(f"publisher: {count} messages on {len(publishers)} topics, acknowledged", file=sys.stderr)
    rclpy.shutdown()
    return 0 if ok else 1


def from_dict(Type, value):
    """An rclpy message of `Type` from a dict of its fields (nested dicts, lists of
    dicts for sequences of messages, lists of numbers for arrays; a float may be
    given as {"bits": u64} for an exact double, or {"bits32": u32} for a float)."""
    msg = Type()
    unknown = set(value) - set(msg.get_fields_and_field_types())
    if unknown:
        raise ValueError(f"{Type.__name__} has no fields {sorted(unknown)}")
    for name, slot in zip(msg.get_fields_and_field_types().keys(), Type.SLOT_TYPES, strict=True):
        if name not in value:
            continue
        setattr(msg, name, convert(slot, value[name]))
    return msg


def convert(slot, value):
    if isinstance(slot, NamespacedType):
        module = importlib.import_module(".".join(slot.namespaces))
        return from_dict(getattr(module, slot.name), value)
    if isinstance(slot, AbstractNestedType):
        items = [convert(slot.value_type, v) for v in value]
        if (isinstance(slot, Array) and isinstance(slot.value_type, BasicType)
                and slot.value_type.typename in ("float", "double")):
            return np.array(items, dtype=np.float32 if slot.value_type.typename == "float" else np.float64)
        return items
    if isinstance(value, dict) and "bits" in value:
        return struct.unpack("<d", struct.pack("<Q", value["bits"]))[0]
    if isinstance(value, dict) and "bits32" in value:
        return struct.unpack("<f", struct.pack("<I", value["bits32"]))[0]
    return value


def main() -> int:
    if sys.argv[1] == "observe":
        return observe(sys.argv[2])
    if sys.argv[1] == "listen":
        return listen(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    if sys.argv[1] == "control":
        return control(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    if sys.argv[1] == "publish":
        return publish(sys.argv[2])
    expected_path, out_path, seconds = sys.argv[1], sys.argv[2], float(sys.argv[3])
    expected = json.load(open(expected_path))
    rclpy.init()
    peer = rclpy.create_node("rclpy_peer")
    follower = rclpy.create_node("sim_time_follower",
                                 parameter_overrides=[Parameter("use_sim_time", value=True)])
    executor = rclpy.executors.SingleThreadedExecutor()
    executor.add_node(peer)
    executor.add_node(follower)
    out = open(out_path, "w")
    clock_stamps = set()

    def writer(topic):
        def callback(msg):
            out.write(f"{topic} {serialized(msg)[0].hex()}\n")
            if topic.endswith("/clock"):
                clock_stamps.add(msg.clock.sec * 10**9 + msg.clock.nanosec)
        return callback

    subscriptions = []
    for topic, type_name, durability in expected["subscribe"]:
        qos = subscription_qos(durability)
        subscriptions.append(peer.create_subscription(get_message(type_name), topic, writer(topic), qos))
    Twist = get_message("geometry_msgs/msg/Twist")
    twist = Twist()
    twist.linear.x, twist.angular.z = expected["twist"]
    teleop = peer.create_publisher(Twist, expected["twist_topic"], 10)

    graph_ok, problems = False, ["not checked"]
    follower_times = []
    started = time.monotonic()
    last_twist = 0.0
    sim_seen = False
    while time.monotonic() - started < seconds:
        executor.spin_once(timeout_sec=0.005)
        now = time.monotonic()
        if now - last_twist >= 0.02:
            teleop.publish(twist)
            last_twist = now
            follower_times.append(follower.get_clock().now().nanoseconds)
            present = ("sim_node", "/") in set(peer.get_node_names_and_namespaces())
            if present:
                sim_seen = True
            elif sim_seen:
                break  # the episode is over and sim_node has left
            if not graph_ok and present:
                problems = graph_problems(peer, expected)
                graph_ok = not problems
                if graph_ok:
                    print(f"graph as expected after {now - started:.2f} s", file=sys.stderr)
                    # Informational (issue 23): the RIHS01 type hash rmw reads for our
                    # endpoints (RustDDS sends no USER_DATA, so INVALID is expected).
                    hashes = {str(getattr(info, "topic_type_hash", "n/a"))
                              for topic, _ in peer.get_topic_names_and_types()
                              for info in peer.get_publishers_info_by_topic(topic)
                              if (info.node_name, info.node_namespace) == ("sim_node", "/")}
                    print(f"type hashes of sim_node's publishers: {sorted(hashes)}", file=sys.stderr)
    for _ in range(50):
        executor.spin_once(timeout_sec=0.002)
    out.close()
    failed = False
    if not graph_ok:
        print("graph: " + "\n  ".join(problems), file=sys.stderr)
        failed = True
    # Time: the follower's clock reads simulated time (a /clock stamp), not the system's.
    sim_times = [t for t in follower_times if t != 0]
    if not sim_times or not clock_stamps:
        print(f"time: the use_sim_time node never left 0 ({len(clock_stamps)} /clock received)",
              file=sys.stderr)
        failed = True
    else:
        strange = [t for t in sim_times if t not in clock_stamps and t >= min(clock_stamps)]
        backwards = [(a, b) for a, b in zip(sim_times, sim_times[1:]) if b < a]
        if strange or backwards or max(sim_times) < max(clock_stamps) // 2:
            print(f"time: follower read {strange[:5]} (not /clock stamps), went back {backwards[:5]},"
                  f" reached {max(sim_times)} of {max(clock_stamps)} ns", file=sys.stderr)
            failed = True
        else:
            print(f"time: use_sim_time followed /clock to {max(sim_times) / 1e9} s", file=sys.stderr)
    rclpy.shutdown()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
