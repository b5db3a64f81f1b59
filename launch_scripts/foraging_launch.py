"""What the launch files share: where a package's executable is.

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
