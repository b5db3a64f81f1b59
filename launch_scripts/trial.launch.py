"""A post-evaluation trial: sim_node and one controller_node per robot.

Works with the `launch` of ROS 2 Humble and Jazzy alike (only ExecuteProcess,
OpaqueFunction and OnProcessExit -> Shutdown, which both have; the XML attribute
`on_exit="shutdown"` exists only from Jazzy on):

    ros2 launch launch_scripts/trial.launch.py team:=team/ episode_seed:=3
    ros2 launch launch_scripts/trial.launch.py genome:=g.genome robots:=4
    ros2 launch sim_node trial.launch.py team:=team/   # colcon-installed

`team` is a directory of robot_<i>.genome files, i = 0..S-1, as `evolution_node
extract-team` writes it (which robots are droppers and which collectors is decided
there, once); robot i runs robot_<i>.genome. Or `genome` and `robots`: a
homogeneous team of S robots running one genome file. The executables are taken from the
colcon install (`install/<pkg>/lib/<pkg>/`) when ament knows the packages, else
from PATH (e.g. `export PATH=$PWD/target/release:$PATH` after `cargo build
--release -p sim_node -p controller_node`). When the simulator exits at the end
of the episode, the launch shuts down, stopping the controllers.
"""

import os
import re
import sys

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, ExecuteProcess, OpaqueFunction
from launch.substitutions import LaunchConfiguration

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from foraging_launch import executable, shutdown_after  # noqa: E402  (beside this file)


def team_genomes(team, genome, robots):
    """Robot i's genome file, for every robot: from the team directory, or one file S times."""
    if bool(team) == bool(genome):
        raise ValueError('give either team:=DIR (robot_<i>.genome files) or genome:=FILE')
    if genome:
        if int(robots) < 1:
            raise ValueError(f'robots must be at least 1, got {robots}')
        return [genome] * int(robots)
    present = set(os.listdir(team)) if os.path.isdir(team) else set()
    numbered = [name for name in present if re.fullmatch(r'robot_\d+\.genome', name)]
    for name in sorted(numbered):
        if name != f'robot_{int(name[6:-7])}.genome':
            raise ValueError(
                f"{team} holds {name}, which is not a robot's file name: robot i's is "
                f'robot_<i>.genome, i without leading zeros (robot_{int(name[6:-7])}.genome); rename it')
    count = len(numbered)
    if count == 0:
        raise ValueError(f'{team} holds no robot_<i>.genome (write it with evolution_node extract-team)')
    genomes = [os.path.join(team, f'robot_{i}.genome') for i in range(count)]
    missing = [g for g in genomes if os.path.basename(g) not in present]
    if missing:
        raise ValueError(f'{team} has {count} genome files but no {os.path.basename(missing[0])}')
    return genomes


def nodes(context):
    """The processes of the trial, from the launch arguments."""
    arg = lambda name: LaunchConfiguration(name).perform(context)  # noqa: E731
    genomes = team_genomes(arg('team'), arg('genome'), arg('robots'))
    robots = len(genomes)
    trial_id = arg('trial_id') or arg('episode_seed')
    controllers = [
        ExecuteProcess(
            name=f'controller_{i}',
            cmd=[
                executable('controller_node'), '--genome', genome, '--robot', str(i),
                '--trial-id', trial_id,
            ],
            output='screen',
        )
        for i, genome in enumerate(genomes)
    ]
    sim = ExecuteProcess(
        name='sim',
        cmd=[
            executable('sim_node'), '--robots', str(robots), '--episode-seed', arg('episode_seed'),
            '--trial-id', trial_id, '--ticks', arg('ticks'), '--mode', arg('mode'), '--bag', arg('bag'),
        ],
        output='screen',
    )
    shutdown = shutdown_after(sim, 'the episode is over')
    return [*controllers, sim, shutdown]


def generate_launch_description():
    """Arguments, then the processes (see the module docstring)."""
    return LaunchDescription([
        DeclareLaunchArgument('team', default_value='', description='directory of robot_<i>.genome files (evolution_node extract-team)'),
        DeclareLaunchArgument('genome', default_value='', description='one genome file for a homogeneous team (with robots)'),
        DeclareLaunchArgument('robots', default_value='2', description='team size S with genome'),
        DeclareLaunchArgument('episode_seed', default_value='0', description='episode seed of the trial'),
        DeclareLaunchArgument('trial_id', default_value='', description='trial id on the wire, keeping trials on one DDS domain apart (default: the episode seed)'),
        DeclareLaunchArgument('ticks', default_value='600', description='control ticks (10 per second)'),
        DeclareLaunchArgument('mode', default_value='lockstep', description='lockstep or free-run'),
        DeclareLaunchArgument('bag', default_value='trial.mcap', description='recording of the trial'),
        OpaqueFunction(function=nodes),
    ])
