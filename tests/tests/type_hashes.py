#!/usr/bin/env python3
"""Checks RIHS01 type hashes (REP 2011) against Python's `rosbags`.

Reads lines `TYPE_NAME HASH` on stdin (what the Rust side computed) and compares
each with `rosbags`' own hash of that type: for the standard types from rosbags'
ROS 2 Jazzy typestore (its own copies of the definitions), for `foraging_msgs`
from the package's .msg files. Exits non-zero on any difference.

    python3 tests/tests/type_hashes.py MSGS_DIR < hashes.txt
"""

import sys
from pathlib import Path

from rosbags.typesys import Stores, get_types_from_msg, get_typestore


def foraging_types(msgs_dir):
    """The foraging_msgs definitions."""
    types = {}
    for path in sorted((msgs_dir / 'msg').glob('*.msg')):
        types.update(get_types_from_msg(path.read_text(), f'foraging_msgs/msg/{path.stem}'))
    return types


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    store = get_typestore(Stores.ROS2_JAZZY)
    store.register(foraging_types(Path(sys.argv[1])))
    checked = 0
    failures = []
    for line in sys.stdin:
        if not line.strip():
            continue
        typename, ours = line.split()
        theirs = store.hash_rihs01(typename)
        if ours != theirs:
            failures.append(f'{typename}: ours {ours}, rosbags {theirs}')
        checked += 1
    for failure in failures:
        print(failure)
    if failures:
        sys.exit(f'{len(failures)} of {checked} hashes differ')
    print(f'ok: {checked} hashes equal rosbags\'')


if __name__ == '__main__':
    main()
