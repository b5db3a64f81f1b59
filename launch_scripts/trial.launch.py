"""A post-evaluation trial: sim_node and one controller_node per robot.

Works with the `launch` of ROS 2 Humble and Jazzy alike (only ExecuteProcess,
OpaqueFunction and OnProcessExit -> Shutdown, which both have; the XML attribute
`on_exit="shutdown"` exists only from Jazzy on):

    ros2 launch launch_scripts/trial.launch.py dropper:=d.json collector:=c.json robots:=4 seed:=3
    ros2 launch sim_node trial.launch.py dropper:=d.json collector:=c.json   # colcon-installed

Robots 0..S/2-1 run the dropper genome, S/2..S-1 the collector genome (give the
same file twice for a homogeneous team). The executables are taken from the
colcon install (`install/<pkg>/lib/<pkg>/`) when ament knows the packages, else
from PATH (e.g. `export PATH=$PWD/target/release:$PATH` after `cargo build
--release -p sim_node -p controller_node`). When the simulator exits at the end
of the episode, the launch shuts down, stopping the controllers.
"""

import shutil

from launch import LaunchDescription
from launch.actions import (
    DeclareLaunchArgument,
    EmitEvent,
    ExecuteProcess,
    OpaqueFunction,
    RegisterEventHandler,
)
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration


def executable(package):
    """The package's executable: colcon's install if ament indexes it, else PATH's."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_prefix

        try:
            return f'{get_package_prefix(package)}/lib/{package}/{package}'
        except (PackageNotFoundError, OSError):  # OSError: AMENT_PREFIX_PATH unset
            pass
    except ImportError:
        pass
    return shutil.which(package) or package


def nodes(context):
    """The processes of the trial, from the launch arguments."""
    arg = lambda name: LaunchConfiguration(name).perform(context)  # noqa: E731
    robots = int(arg('robots'))
    if robots < 1:
        raise ValueError(f'robots must be at least 1, got {robots}')
    controllers = []
    for i in range(robots):
        genome = arg('dropper') if i < robots // 2 or robots == 1 else arg('collector')
        controllers.append(ExecuteProcess(
            name=f'controller_{i}',
            cmd=[executable('controller_node'), '--genome', genome, '--robot', str(i)],
            output='screen',
        ))
    sim = ExecuteProcess(
        name='sim',
        cmd=[
            executable('sim_node'), '--robots', str(robots), '--seed', arg('seed'),
            '--ticks', arg('ticks'), '--mode', arg('mode'), '--bag', arg('bag'),
        ],
        output='screen',
    )
    shutdown = RegisterEventHandler(OnProcessExit(
        target_action=sim,
        on_exit=[EmitEvent(event=Shutdown(reason='the episode is over'))],
    ))
    return [*controllers, sim, shutdown]


def generate_launch_description():
    """Arguments, then the processes (see the module docstring)."""
    return LaunchDescription([
        DeclareLaunchArgument('dropper', description='genome file of robots 0..S/2-1'),
        DeclareLaunchArgument('collector', description='genome file of robots S/2..S-1'),
        DeclareLaunchArgument('robots', default_value='2', description='team size S'),
        DeclareLaunchArgument('seed', default_value='0', description='seed of the trial'),
        DeclareLaunchArgument('ticks', default_value='600', description='control ticks (10 per second)'),
        DeclareLaunchArgument('mode', default_value='lockstep', description='lockstep or free-run'),
        DeclareLaunchArgument('bag', default_value='trial.mcap', description='recording of the trial'),
        OpaqueFunction(function=nodes),
    ])
