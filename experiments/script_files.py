"""The file rules every Python script of ours keeps, as the C++ side keeps them
(src/util/atomic_file.h, src/util/file_identity.h):

- an input is a regular file: a FIFO, a device or a folder is refused before anything is read
  from it (a FIFO would block forever, /dev/zero would fill the memory);
- an output is a regular file or a new path; a device, FIFO, socket or folder is refused (a
  rename would replace it with a regular file), through symlinks too; a symlink is replaced by
  the new file, never written through (a link planted in a shared run folder must not make a
  report land on its target);
- an output is never one of the script's inputs, nor another of its outputs (the same file by
  device and inode, or the same normalised path for files not there yet);
- an output is written to a temporary file beside it and renamed into place, so an error or
  Ctrl-C leaves the old file (or nothing), never half a file.

Refusals raise FileRuleError(path, what); run(script, main, ...) prints one line
"SCRIPT: error: PATH: what is wrong" and exits 2, as `game` does. A malformed input (a run
folder's summary.json without a field, or with a string where a number belongs) is said the
same way, naming the file and the field: read_json's objects name a missing field themselves,
and any other error reading them is put on the last field read (run() below).
"""
import json
import os
import secrets
import stat
import sys


class FileRuleError(Exception):
    def __init__(self, path, what):
        super().__init__(f"{path}: {what}")
        self.path, self.what = path, what


def _kind(mode):
    for test, name in ((stat.S_ISDIR, "a folder"), (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return name
    return "a special file"


# (device, inode) -> path of every input this process opened, so that no output lands on one.
_inputs_read = {}


def open_input(path, binary=False):
    """Opens an input for reading, refusing anything but a regular file before reading a byte."""
    try:
        # O_NONBLOCK: opening a FIFO would otherwise wait for a writer before fstat could look.
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except FileNotFoundError:
        raise FileRuleError(path, "no such file") from None
    except OSError as e:
        raise FileRuleError(path, f"cannot open for reading: {e.strerror}") from None
    info = os.fstat(fd)
    if not stat.S_ISREG(info.st_mode):
        os.close(fd)
        raise FileRuleError(path, f"is {_kind(info.st_mode)}, not a regular file; an input must be a regular file")
    os.set_blocking(fd, True)
    _inputs_read[(info.st_dev, info.st_ino)] = path
    _last_read[:] = [path, None]
    return os.fdopen(fd, "rb") if binary else os.fdopen(fd, "r", encoding="utf-8")


# (file, field) of the last input read (field None for a file read as a whole), for the message
# of an error that a malformed input causes in a script's own code.
_last_read = [None, None]


def _field_name(where, key):
    return f"{where}[{key}]" if isinstance(key, int) else f"{where}.{key}" if where else str(key)


class _Named:
    """A JSON object or array of an input that knows its file and field: a missing field is a
    FileRuleError naming both; each field read is remembered (_last_read)."""

    def _read(self, key, read, missing=""):
        where = _field_name(self._where, key)
        try:
            value = read(self, key)
        except (KeyError, IndexError):
            raise FileRuleError(self._file, f"field '{where}' is missing{missing}") from None
        _last_read[:] = [self._file, where]
        return value


class _Object(_Named, dict):
    def __getitem__(self, key):
        return self._read(key, dict.__getitem__)


class _Array(_Named, list):
    """An array of objects or arrays (one of numbers or strings stays a plain list)."""

    def __getitem__(self, index):
        if not isinstance(index, int):
            return list.__getitem__(self, index)  # a slice
        return self._read(index, list.__getitem__, f" (the array has {len(self)} items)")


def _named(value, path, where):
    if isinstance(value, dict):
        named = _Object((k, _named(v, path, _field_name(where, k))) for k, v in value.items())
    elif isinstance(value, list) and any(isinstance(v, (dict, list)) for v in value):
        named = _Array(_named(v, path, _field_name(where, i)) for i, v in enumerate(value))
    else:
        return value  # a number, a string, an array of them
    named._file, named._where = path, where
    return named


def read_json(path):
    with open_input(path) as f:
        try:
            value = json.load(f)
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise FileRuleError(path, f"not JSON ({e})") from None
    return _named(value, path, "")


def _identity(path):
    """What names one file: (device, inode) for a file that is there, else the normalised path."""
    try:
        info = os.stat(path)
        return info.st_dev, info.st_ino
    except OSError:
        return os.path.realpath(path)


def output_target(path):
    """The file a write to `path` lands on (through symlinks); refuses what is not a regular file
    or a new path in an existing folder."""
    target = os.path.realpath(path)
    try:
        info = os.stat(target)
    except FileNotFoundError:
        if not os.path.isdir(os.path.dirname(target)):
            raise FileRuleError(path, "its folder does not exist") from None
        return target
    except OSError as e:
        raise FileRuleError(path, e.strerror) from None
    if not stat.S_ISREG(info.st_mode):
        through = "" if target == os.path.abspath(path) else f" (through the symlink to {target})"
        raise FileRuleError(path, f"is {_kind(info.st_mode)}{through}, not a regular file; an output must be a regular file or a new path")
    return target


def check_files(inputs=(), outputs=()):
    """Refuses, before any work, an output that output_target refuses, that is the same file as
    one of the inputs, or the same as another output. inputs, outputs: (option, path) pairs, the
    option naming the argument for the message; a path of None is skipped."""
    outputs = [(option, path) for option, path in outputs if path is not None]
    for k, (option, path) in enumerate(outputs):
        output_target(path)
        for in_option, in_path in inputs:
            if in_path is not None and _identity(in_path) == _identity(path):
                raise FileRuleError(path, f"{option} and {in_option} name the same file: the output would overwrite the input; "
                                          f"give {option} another path")
        for other_option, other in outputs[k + 1:]:
            if _identity(other) == _identity(path):
                raise FileRuleError(path, f"{option} and {other_option} name the same file; give each output its own path")


def write_atomically(path, write, binary=False):
    """Calls write(f) with a file open on a temporary beside `path`, then renames it onto `path`
    (a symlink there is replaced, its target left alone); on any error (Ctrl-C included) the
    temporary is removed and `path` is untouched."""
    target = output_target(path)
    read_as = _inputs_read.get(_identity(target))
    if read_as is not None:
        raise FileRuleError(path, f"is the same file as the input {read_as}: the output would overwrite it")
    # The name the C++ writers use (NAME.tmp.PID.HEX), so a leftover of a killed process is known as one.
    temporary = f"{path}.tmp.{os.getpid()}.{secrets.token_hex(4)}"
    try:
        fd = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        with (os.fdopen(fd, "wb") if binary else os.fdopen(fd, "w", encoding="utf-8")) as f:
            write(f)
        os.replace(temporary, path)
    except BaseException as e:
        try:
            os.unlink(temporary)
        except FileNotFoundError:
            pass
        if isinstance(e, OSError):
            raise FileRuleError(path, f"cannot write: {e.strerror or e}") from None
        raise


def write_text(path, text):
    write_atomically(path, lambda f: f.write(text))


def save_figure(fig, path, dpi, file_format="png"):
    """A matplotlib figure into `path` (written atomically; the format is given, not guessed
    from the name)."""
    write_atomically(path, lambda f: fig.savefig(f, dpi=dpi, format=file_format), binary=True)


# What a script's own code raises on an input of the wrong shape (a string formatted as a
# number, a number indexed as an object, an empty list averaged).
_MALFORMED_INPUT = (KeyError, IndexError, TypeError, ValueError, AttributeError, ZeroDivisionError)


def run(script, main, *args):
    """main(*args), with a refused file reported as the one line "SCRIPT: error: ..." and exit 2;
    an error from a malformed input, as the one line naming the file and the last field read."""
    try:
        return main(*args)
    except FileRuleError as e:
        message = str(e)
    except _MALFORMED_INPUT as e:
        path, field = _last_read
        if path is None:
            raise  # no input read yet: a bug of the script, not a file's fault
        what = " ".join(f"{type(e).__name__}: {e}".split())  # one line
        message = f"{path}: " + (f"field '{field}' is malformed ({what})" if field else f"malformed ({what})")
    print(f"{script}: error: {message}", file=sys.stderr)
    sys.exit(2)
