"""The mapping tools on a source dataset and a target models bundle, given as objects (Dataset,
ModelBundle) or as paths of the files the CLI writes. A mapping is written as for `game
fitness`: "s0,s1,...|a0,a1,..." by index or by source name, or given as (state_genes,
action_genes)."""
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
    dataset file). One fitness cache per problem, as in `game fitness`."""

    def __init__(self, models, source):
        self.models = models if isinstance(models, ModelBundle) else load_models(models)
        self.source = source if isinstance(source, Dataset) else Dataset.load(source)
        self._problem = _mapping().Problem(self.models._handle, self.source._handle)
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
        """`game evolve`'s JSON as a dict (settings as in src/search/searcher_factory.h), and
        "best": the fittest trial's mapping, {"trial", "fitness", "state", "action", "names"}
        (genes: source indices per target variable and action; names: target -> source)."""
        if settings is not None:
            check_finite(settings, "evolve")
        result = self._problem.evolve(algorithm, settings, int(fes), int(trials), int(seed))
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
