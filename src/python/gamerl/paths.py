"""Paths handed to C++, which would end one at a NUL byte (and read another file than the one
named): refused here with ValueError instead."""
import os


def checked_path(path, what):
    try:
        path = os.fsdecode(os.fspath(path))
    except TypeError:
        raise TypeError(f"{what} path must be a str, bytes or os.PathLike, got {path!r} ({type(path).__name__})") from None
    if "\0" in path:
        raise ValueError(f"{what} path {path!r} contains a NUL byte")
    return path
