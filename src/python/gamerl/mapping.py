"""The mapping tools on a source dataset and a target models bundle, given as objects (Dataset,
ModelBundle) or as paths of the files the CLI writes. A mapping is written as for `game
fitness`: "s0,s1,...|a0,a1,..." by index or by source name, or given as (state_genes,
action_genes)."""
from . import arguments
from .dataset import ARRAYS, Dataset, _mapping
from .models import ModelBundle, check_finite, load_models


def _text(mapping):
    if isinstance(mapping, str):
        return mapping
    try:
        state, action = mapping
        return ",".join(str(g) for g in state) + "|" + ",".join(str(g) for g in action)
    except (TypeError, ValueError):
        raise ValueError(f"a mapping is 'state genes|action genes' or (state_genes, action_genes), got {mapping!r}") from None


class MappingProblem:
    """MappingProblem(models, source): the target task's models (a ModelBundle, or the path of a
    bundle from `game models train`) and the source task's dataset (a Dataset, or the path of a
    dataset file). One fitness cache per problem, as in `game fitness`.

    Threads: fitness, report and pairs share that cache, so they run one thread at a time (a call
    while another thread's is running raises RuntimeError; give each thread its own problem, they
    may share the models and the dataset); evolve makes its own fitness per trial and may run
    from several threads at once, beside them; source_array's views are read-only."""

    def __init__(self, models, source):
        self.models = models if isinstance(models, ModelBundle) else load_models(models)
        self.source = source if isinstance(source, Dataset) else Dataset.load(source)
        self._problem = _mapping().Problem(self.models._handle, self.source._handle)
        self.source_task = self._problem.source_task
        self.target_task = self._problem.target_task

    def fitness(self, mapping, cached=True):
        """The paper's offline fitness: mean over target (action, variable) of 1 - MSE."""
        return self._problem.fitness(_text(mapping), arguments.flag(cached, "cached", "fitness"))

    def report(self, mapping):
        """What `game fitness` prints: {"fitness", "mapping", "genes", "pairs"}."""
        return self._problem.report(_text(mapping))

    def pairs(self, mapping):
        """[{"action", "variable", "mse", "n"}] per target (action, variable)."""
        return self._problem.pairs(_text(mapping))

    def evolve(self, algorithm="game", settings=None, fes=240, trials=1, seed=1):
        """`game evolve`'s JSON as a dict (settings as in src/search/searcher_factory.h), and
        "best": the fittest trial's mapping, {"trial", "fitness", "state", "action", "names"}
        (genes: source indices per target variable and action; names: target -> source)."""
        algorithm = arguments.name(algorithm, "algorithm", "evolve")
        if settings is not None:
            if not isinstance(settings, dict):
                raise TypeError(f"evolve: settings is a dict of the searcher's keys or None, got {type(settings).__name__}")
            check_finite(settings, "evolve")
        fes = arguments.integer(fes, "fes", "evolve", 1, 2 ** 63 - 1)
        trials = arguments.integer(trials, "trials", "evolve", 1)
        seed = arguments.seed(seed, "evolve")
        # C++ refuses, before the search starts, trials whose records would not fit in memory.
        result = self._problem.evolve(algorithm, settings, fes, trials, seed)
        index, best = max(enumerate(result["trials"]), key=lambda t: (t[1]["fitness"], -t[0]))
        result["best"] = {"trial": index, **{k: best[k] for k in ("fitness", "state", "action", "names")}}
        return result

    def source_array(self, which):
        """The source dataset's arrays as read-only NumPy views (no copies): states, actions,
        rewards, next_states, terminated, durations."""
        if which not in ARRAYS:
            raise ValueError(f"source_array: unknown array {which!r} (known: {', '.join(ARRAYS)})")
        return self._problem.source_array(which)


def load(models, source):
    return MappingProblem(models, source)
