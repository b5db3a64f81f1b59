#!/usr/bin/env python3
"""Golden CDR bytes of our message types, from an independent encoder.

The encoder is the pure-Python `rosbags` package (PyPI), which knows the
standard ROS 2 Jazzy types and reads our own .msg files from msgs/msg/. Each
sample below is built again, value for value, in msgs/tests/golden.rs, which
compares the Rust encoding with the bytes written here.

Run, from the repository root (writes msgs/tests/golden/*.cdr):

    pip install 'rosbags>=0.11'
    python3 msgs/tests/golden/make_golden.py

Re-run it only when a sample or a message definition changes, and commit the
.cdr files with the change.
"""

from pathlib import Path

import numpy as np
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

HERE = Path(__file__).resolve().parent
MSGS = HERE.parent.parent  # the msgs crate: msg/


def typestore_with_ours():
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for path in sorted((MSGS / 'msg').glob('*.msg')):
        types.update(get_types_from_msg(path.read_text(), f'foraging_msgs/msg/{path.stem}'))
    store.register(types)
    return store


def main():
    ts = typestore_with_ours()
    T = dict(ts.types)

    def time(sec, nanosec):
        return T['builtin_interfaces/msg/Time'](sec=sec, nanosec=nanosec)

    def header(sec, nanosec, frame):
        return T['std_msgs/msg/Header'](stamp=time(sec, nanosec), frame_id=frame)

    Point = T['geometry_msgs/msg/Point']
    Quaternion = T['geometry_msgs/msg/Quaternion']
    Pose = T['geometry_msgs/msg/Pose']
    Vector3 = T['geometry_msgs/msg/Vector3']
    Color = T['std_msgs/msg/ColorRGBA']

    f64 = lambda xs: np.array(xs, dtype=np.float64)  # noqa: E731
    f32 = lambda xs: np.array(xs, dtype=np.float32)  # noqa: E731
    u32 = lambda xs: np.array(xs, dtype=np.uint32)  # noqa: E731
    u8 = lambda xs: np.array(xs, dtype=np.uint8)  # noqa: E731

    marker = T['visualization_msgs/msg/Marker'](
        header=header(3, 5, 'arena'),
        ns='objects',
        id=7,
        type=3,  # CYLINDER
        action=0,  # ADD
        pose=Pose(
            position=Point(x=0.5, y=1.25, z=0.04),
            orientation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0),
        ),
        scale=Vector3(x=0.1, y=0.1, z=0.08),
        color=Color(r=1.0, g=0.5, b=0.25, a=1.0),
        lifetime=T['builtin_interfaces/msg/Duration'](sec=0, nanosec=0),
        frame_locked=True,
        points=[Point(x=1.0, y=2.0, z=3.0)],
        colors=[Color(r=0.1, g=0.2, b=0.3, a=0.4)],
        texture_resource='',
        texture=T['sensor_msgs/msg/CompressedImage'](
            header=header(0, 0, ''), format='png', data=u8([1, 2, 3])
        ),
        uv_coordinates=[T['visualization_msgs/msg/UVCoordinate'](u=0.5, v=0.75)],
        text='hi',
        mesh_resource='',
        mesh_file=T['visualization_msgs/msg/MeshFile'](filename='m.stl', data=u8([9])),
        mesh_use_embedded_materials=False,
    )

    batch = T['foraging_msgs/msg/EvaluationBatch'](
        worker='w1',
        batch_id=42,
        behaviour='dropper',
        team_size=2,
        substeps=10,
        ticks=600,
        ticks_per_second=10,
        genomes=f64([0.5, -0.25, 1.0]),
        tasks=[
            T['foraging_msgs/msg/EpisodeTask'](index=0, seed=11),
            T['foraging_msgs/msg/EpisodeTask'](index=5, seed=2**63 + 1),
        ],
    )
    worker_status = T['foraging_msgs/msg/WorkerStatus'](
        worker='sim_a', state=1, batch_id=9, threads=2
    )

    samples = {
        'std_msgs__Header': header(1, 2, 'footbot_0/base_link'),
        'rosgraph_msgs__Clock': T['rosgraph_msgs/msg/Clock'](clock=time(59, 900_000_000)),
        'sensor_msgs__LaserScan': T['sensor_msgs/msg/LaserScan'](
            header=header(0, 100_000_000, 'footbot_1/base_link'),
            angle_min=0.0,
            angle_max=6.1086524,
            angle_increment=0.08726646,
            time_increment=0.0,
            scan_time=0.1,
            range_min=0.0,
            range_max=4.0,
            ranges=f32([0.5, 4.0, 1.25]),
            intensities=f32([]),
        ),
        'geometry_msgs__PoseArray': T['geometry_msgs/msg/PoseArray'](
            header=header(2, 0, 'arena'),
            poses=[
                Pose(
                    position=Point(x=0.1, y=5.5, z=0.0),
                    orientation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0),
                ),
                Pose(
                    position=Point(x=1.9, y=0.3, z=0.0),
                    orientation=Quaternion(x=0.0, y=0.0, z=0.7071067811865476, w=0.7071067811865476),
                ),
            ],
        ),
        'tf2_msgs__TFMessage': T['tf2_msgs/msg/TFMessage'](
            transforms=[
                T['geometry_msgs/msg/TransformStamped'](
                    header=header(4, 200_000_000, 'arena'),
                    child_frame_id='footbot_0/base_link',
                    transform=T['geometry_msgs/msg/Transform'](
                        translation=Vector3(x=1.0, y=2.5, z=0.0),
                        rotation=Quaternion(x=0.0, y=0.0, z=-0.5, w=0.8660254037844386),
                    ),
                )
            ]
        ),
        'visualization_msgs__MarkerArray': T['visualization_msgs/msg/MarkerArray'](
            markers=[marker]
        ),
        'foraging_msgs__FootBotSensors': T['foraging_msgs/msg/FootBotSensors'](
            header=header(12, 300_000_000, 'footbot_3/base_link'),
            trial=0x0123456789ABCDEF,
            light=f64([i / 24 for i in range(24)]),
            proximity=f64([1.0 - i / 48 for i in range(24)]),
            ground=f64([0.0, 1 / 3, 2 / 3, 1.0]),
            lidar=f64([0.125 * k for k in range(8)]),
        ),
        'foraging_msgs__WheelVelocities': T['foraging_msgs/msg/WheelVelocities'](
            header=header(12, 300_000_000, 'footbot_3/base_link'),
            trial=0x0123456789ABCDEF,
            left=0.25,
            right=0.75,
        ),
        'foraging_msgs__EpisodeStatus': T['foraging_msgs/msg/EpisodeStatus'](
            header=header(60, 0, ''),
            tick=600,
            ticks_total=600,
            deliveries=17,
            seed=1234567890123,
            state=1,
            message='',
        ),
        'foraging_msgs__GenerationStats': T['foraging_msgs/msg/GenerationStats'](
            header=header(0, 0, ''),
            behaviour='generalist',
            team_size=4,
            run=3,
            generation=17,
            best=12.0,
            mean=3.5,
            median=3.0,
            std=2.25,
            fitness=f64([12.0, 0.0, 3.0]),
            best_genome=f64([0.1, -0.2]),
            seed=7,
        ),
        'foraging_msgs__EvaluationBatch': batch,
        'foraging_msgs__EvaluationResults': T['foraging_msgs/msg/EvaluationResults'](
            worker='w1', batch_id=42, indices=u32([0, 5]), fitness=f64([3.0, 8.0]), error='',
            error_kind=0,
        ),
        'foraging_msgs__WorkerStatus': worker_status,
    }
    for name, msg in samples.items():
        data = ts.serialize_cdr(msg, msg.__msgtype__, little_endian=True)
        assert ts.deserialize_cdr(data, msg.__msgtype__) is not None
        (HERE / f'{name}.cdr').write_bytes(bytes(data))
        print(f'{name}.cdr: {len(data)} bytes')


if __name__ == '__main__':
    main()
