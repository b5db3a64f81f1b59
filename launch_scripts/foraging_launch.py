"""What the launch files share: where a package's executable is, and the end of
the launch with its main process.

Imported by trial.launch.py and distributed_evolution.launch.py, which put their
own directory on sys.path first (this file is installed beside them).
"""

import shutil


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


def shutdown_after(process, reason):
    """The event handler that shuts the launch down when `process` exits (ROS 2
    Humble and Jazzy alike: OnProcessExit -> Shutdown)."""
    from launch.actions import EmitEvent, RegisterEventHandler
    from launch.event_handlers import OnProcessExit
    from launch.events import Shutdown

    return RegisterEventHandler(OnProcessExit(
        target_action=process,
        on_exit=[EmitEvent(event=Shutdown(reason=reason))],
    ))
