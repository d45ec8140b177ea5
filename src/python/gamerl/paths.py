"""Paths handed to C++, which would end one at a NUL byte (and read another file than the one
named): refused here with ValueError instead."""
import os


def checked_path(path, what):
    path = os.fsdecode(os.fspath(path))
    if "\0" in path:
        raise ValueError(f"{what} path {path!r} contains a NUL byte")
    return path
