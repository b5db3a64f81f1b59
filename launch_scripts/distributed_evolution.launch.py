"""Distributed evolution: sim_node workers and the evolution node on one experiment.

The launch twin of distributed_evolution.sh; works with the `launch` of ROS 2
Humble and Jazzy alike (OnProcessExit -> Shutdown rather than the Jazzy-only XML
`on_exit="shutdown"`):

    ros2 launch launch_scripts/distributed_evolution.launch.py experiment:=experiments/small.toml workers:=2

Executables as in trial.launch.py: colcon's install when ament indexes the
packages, else PATH. Workers on other machines join by running `sim_node
--worker --name NAME` on the same ROS_DOMAIN_ID. When evolution ends, the launch
shuts down, stopping the workers.
"""

import os
import sys

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, ExecuteProcess, OpaqueFunction
from launch.substitutions import LaunchConfiguration

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from foraging_launch import executable, shutdown_after  # noqa: E402  (beside this file)


def processes(context):
    """The workers and the evolution node, from the launch arguments."""
    arg = lambda name: LaunchConfiguration(name).perform(context)  # noqa: E731
    workers = int(arg('workers'))
    if workers < 1:
        raise ValueError(f'workers must be at least 1, got {workers}')
    pool = [
        ExecuteProcess(
            name=f'sim_worker_{i}',
            cmd=[executable('sim_node'), '--worker', '--name', f'sim_worker_{i}',
                 '--threads', arg('threads')],
            output='screen',
        )
        for i in range(workers)
    ]
    evolution = ExecuteProcess(
        name='evolution_node',
        cmd=[executable('evolution_node'), 'evolve', arg('experiment'), '--workers', 'dds'],
        output='screen',
    )
    shutdown = shutdown_after(evolution, 'evolution is over')
    return [*pool, evolution, shutdown]


def generate_launch_description():
    """Arguments, then the processes (see the module docstring)."""
    return LaunchDescription([
        DeclareLaunchArgument('experiment', description='experiment file (TOML)'),
        DeclareLaunchArgument('workers', default_value='2', description='sim_node workers'),
        DeclareLaunchArgument('threads', default_value='1', description='episode threads per worker'),
        OpaqueFunction(function=processes),
    ])
