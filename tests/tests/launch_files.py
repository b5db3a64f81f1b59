"""The launch files' own logic, without ROS 2's `launch` package (not installable
here): a stand-in `launch` records what the launch files declare, and each
file's OpaqueFunction is performed with given arguments, so that the processes
it would start (executables and command lines) are checked.

Usage: python launch_files.py LAUNCH_DIR. Exit status 0 when every check passed.
Driven by tests/tests/trial_script.rs.
"""
import importlib.util
import os
import sys
import tempfile
import types


class Recorded:
    """Any launch action or event: keeps its arguments."""

    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


class LaunchConfiguration:
    def __init__(self, name):
        self.name = name

    def perform(self, context):
        return context[self.name]


def stand_in_launch():
    """Modules `launch`, `launch.actions`, … with recording classes."""
    launch = types.ModuleType('launch')
    launch.LaunchDescription = lambda entities: entities
    modules = {'launch': launch}
    for name, members in {
        'actions': ['DeclareLaunchArgument', 'EmitEvent', 'ExecuteProcess', 'OpaqueFunction',
                    'RegisterEventHandler'],
        'event_handlers': ['OnProcessExit'],
        'events': ['Shutdown'],
    }.items():
        module = types.ModuleType(f'launch.{name}')
        for member in members:
            setattr(module, member, type(member, (Recorded,), {}))
        modules[f'launch.{name}'] = module
        setattr(launch, name, module)
    substitutions = types.ModuleType('launch.substitutions')
    substitutions.LaunchConfiguration = LaunchConfiguration
    modules['launch.substitutions'] = substitutions
    sys.modules.update(modules)


def processes(path, **given):
    """The ExecuteProcess actions of the launch file at `path` with arguments `given`
    (the declared defaults for the rest): name -> command line."""
    spec = importlib.util.spec_from_file_location(os.path.basename(path)[:-3], path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    entities = module.generate_launch_description()
    context = {}
    for entity in entities:
        if type(entity).__name__ == 'DeclareLaunchArgument':
            context[entity.args[0]] = entity.kwargs.get('default_value')
    unknown = set(given) - set(context)
    assert not unknown, f'{path} declares no {unknown}'
    context.update(given)
    (opaque,) = [e for e in entities if type(e).__name__ == 'OpaqueFunction']
    actions = opaque.kwargs['function'](context)
    started = {
        a.kwargs['name']: [os.path.basename(a.kwargs['cmd'][0]), *a.kwargs['cmd'][1:]]
        for a in actions if type(a).__name__ == 'ExecuteProcess'
    }
    # The launch ends when its main process does.
    (handler,) = [a for a in actions if type(a).__name__ == 'RegisterEventHandler']
    (on_exit,) = handler.args
    assert type(on_exit).__name__ == 'OnProcessExit', on_exit
    (event,) = on_exit.kwargs['on_exit']
    assert type(event.kwargs['event']).__name__ == 'Shutdown', event.kwargs
    started['shutdown after'] = on_exit.kwargs['target_action'].kwargs['name']
    return started


def fails(message, call):
    try:
        call()
    except ValueError as error:
        assert message in str(error), f'{message!r} not in {error}'
        return
    raise AssertionError(f'no error {message!r}')


def main() -> int:
    launch_dir = sys.argv[1]
    stand_in_launch()
    trial = os.path.join(launch_dir, 'trial.launch.py')
    with tempfile.TemporaryDirectory() as team:
        for i in (0, 2, 1):
            open(os.path.join(team, f'robot_{i}.genome'), 'w').close()
        started = processes(trial, team=team, episode_seed='7')
        assert started['shutdown after'] == 'sim', started
        assert started['sim'] == [
            'sim_node', '--robots', '3', '--episode-seed', '7', '--trial-id', '7', '--ticks', '600',
            '--mode', 'lockstep', '--bag', 'trial.mcap',
        ], started['sim']
        for i in range(3):
            assert started[f'controller_{i}'] == [
                'controller_node', '--genome', os.path.join(team, f'robot_{i}.genome'),
                '--robot', str(i), '--trial-id', '7',
            ], started
        own = processes(trial, team=team, episode_seed='7', trial_id='12')
        assert own['sim'][5:7] == ['--trial-id', '12'], own['sim']
        assert own['controller_0'][-2:] == ['--trial-id', '12'], own['controller_0']
        open(os.path.join(team, 'robot_01.genome'), 'w').close()
        fails("holds robot_01.genome, which is not a robot's file name", lambda: processes(trial, team=team))
        os.remove(os.path.join(team, 'robot_01.genome'))
        os.remove(os.path.join(team, 'robot_1.genome'))
        fails('has 2 genome files but no robot_1.genome', lambda: processes(trial, team=team))
        os.remove(os.path.join(team, 'robot_0.genome'))
        os.remove(os.path.join(team, 'robot_2.genome'))
        fails('holds no robot_<i>.genome', lambda: processes(trial, team=team))
    started = processes(trial, genome='g.json', robots='2')
    assert [started[f'controller_{i}'][2] for i in range(2)] == ['g.json', 'g.json'], started
    assert started['sim'][:3] == ['sim_node', '--robots', '2'], started['sim']
    fails('give either team:=DIR', lambda: processes(trial))

    evolution = os.path.join(launch_dir, 'distributed_evolution.launch.py')
    started = processes(evolution, experiment='e.toml', workers='2')
    assert started == {
        'sim_worker_0': ['sim_node', '--worker', '--name', 'sim_worker_0', '--threads', '1'],
        'sim_worker_1': ['sim_node', '--worker', '--name', 'sim_worker_1', '--threads', '1'],
        'evolution_node': ['evolution_node', 'evolve', 'e.toml', '--workers', 'dds'],
        'shutdown after': 'evolution_node',
    }, started
    fails('workers must be at least 1', lambda: processes(evolution, experiment='e.toml', workers='0'))
    print('launch files: every check passed', file=sys.stderr)
    return 0


if __name__ == '__main__':
    sys.exit(main())
