"""Gymnasium and PettingZoo for the tests, as users have them: installed, else their released
sources in ../shared/realclients beside the repository (put first on sys.path here). Import this
before gamerl, whose envs stand on whichever bases import. `gymnasium` / `pettingzoo` are the
modules or None; NO_GYMNASIUM / NO_PETTINGZOO the reason a test skips without them."""
import importlib.util
import os
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
REALCLIENTS = os.path.normpath(os.path.join(REPO, "..", "shared", "realclients"))
if importlib.util.find_spec("gymnasium") is None and os.path.isdir(REALCLIENTS):
    sys.path.insert(0, REALCLIENTS)

try:
    import gymnasium
except ImportError:
    gymnasium = None
try:
    import pettingzoo
except ImportError:
    pettingzoo = None

NO_GYMNASIUM = f"gymnasium is neither installed nor in {REALCLIENTS}"
NO_PETTINGZOO = f"pettingzoo is neither installed nor in {REALCLIENTS}"
