"""The mapping tools on a source dataset and a target models bundle (LibTorch is loaded with
this module, not with `import gamerl`). A mapping is written as for `game fitness`:
"s0,s1,...|a0,a1,..." by index or by source name, or given as (state_genes, action_genes)."""
import math
import numbers
import os

from . import _mapping

_ARRAYS = ("states", "actions", "rewards", "next_states", "terminated", "durations")


def _text(mapping):
    if isinstance(mapping, str):
        return mapping
    try:
        state, action = mapping
        return ",".join(str(g) for g in state) + "|" + ",".join(str(g) for g in action)
    except (TypeError, ValueError):
        raise ValueError(f"a mapping is 'state genes|action genes' or (state_genes, action_genes), got {mapping!r}") from None


def _path(path, what):
    """A path for C++, which would end it at a NUL byte (reading another file than the one named)."""
    path = os.fsdecode(os.fspath(path))
    if "\0" in path:
        raise ValueError(f"{what} path {path!r} contains a NUL byte")
    return path


def _check_finite(settings, where=""):
    """NaN or inf in a setting, named by its key (JSON, which carries the settings to C++, has neither)."""
    items = settings.items() if isinstance(settings, dict) else enumerate(settings) if isinstance(settings, (list, tuple)) else ()
    for key, value in items:
        name = f"{where}.{key}" if where else str(key)
        if isinstance(value, numbers.Real) and not math.isfinite(value):
            raise ValueError(f"evolve: setting '{name}' is {value}; settings are finite numbers")
        _check_finite(value, name)


class MappingProblem:
    """load(models, source): the target task's models (`game models train`) and the source
    task's dataset (`game data collect`). One fitness cache per problem, as in `game fitness`."""

    def __init__(self, models, source):
        self._problem = _mapping.Problem(_path(models, "models"), _path(source, "source"))
        self.source_task = self._problem.source_task
        self.target_task = self._problem.target_task

    def fitness(self, mapping, cached=True):
        """The paper's offline fitness: mean over target (action, variable) of 1 - MSE."""
        return self._problem.fitness(_text(mapping), cached)

    def report(self, mapping):
        """What `game fitness` prints: {"fitness", "mapping", "genes", "pairs"}."""
        return self._problem.report(_text(mapping))

    def pairs(self, mapping):
        """[{"action", "variable", "mse", "n"}] per target (action, variable)."""
        return self._problem.pairs(_text(mapping))

    def evolve(self, algorithm="game", settings=None, fes=240, trials=1, seed=1):
        """`game evolve`'s JSON as a dict; settings as in src/search/searcher_factory.h."""
        if settings is not None:
            _check_finite(settings)
        return self._problem.evolve(algorithm, settings, int(fes), int(trials), int(seed))

    def source_array(self, which):
        """The source dataset's arrays as read-only NumPy views (no copies): states, actions,
        rewards, next_states, terminated, durations."""
        if which not in _ARRAYS:
            raise ValueError(f"source_array: unknown array {which!r} (known: {', '.join(_ARRAYS)})")
        return self._problem.source_array(which)


def load(models, source):
    return MappingProblem(models, source)
