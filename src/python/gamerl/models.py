"""The target task's transition networks (one per action x state variable) as a ModelBundle:
trained from a Dataset by `game models train`'s grid search with k-fold cross-validation and its
training kernel (the same data, grid, folds and seed give the same networks), or loaded from a
bundle file. `save(path)` writes the TorchScript bundle `game models train` writes, which
`torch.jit.load` reads; gamerl and the CLI load one as data, never running its code."""
import math
import numbers

import numpy as np

from . import arguments
from .dataset import Dataset, _mapping
from .paths import checked_path
from .task import task_of


def check_finite(settings, what, where=""):
    """NaN or inf in a setting, named by its key (JSON, which carries settings to C++, has neither)."""
    items = settings.items() if isinstance(settings, dict) else enumerate(settings) if isinstance(settings, (list, tuple)) else ()
    for key, value in items:
        name = f"{where}.{key}" if where else str(key)
        if isinstance(value, numbers.Real) and not math.isfinite(value):
            raise ValueError(f"{what}: setting '{name}' is {value}; settings are finite numbers")
        check_finite(value, what, name)


class ModelBundle:
    def __init__(self, handle):
        self._handle = handle
        self.task = task_of(handle.task)

    @property
    def report(self):
        """The training report: grid, folds, seed, each network's chosen setting, CV and test MSE."""
        return self._handle.report

    @property
    def origin(self):
        return self._handle.origin

    def save(self, path):
        """Writes the TorchScript bundle (atomically), its report inside as report.json."""
        self._handle.save(checked_path(path, "models"))

    def predict(self, scaled_states):
        """Every network's prediction, as the bundle's forward(): scaled states [B, m] (each
        variable min-max scaled to [0, 1] by the task's bounds) -> [v, B, m], scaled."""
        return self._handle.predict(np.asarray(scaled_states, dtype=np.float32))

    def __repr__(self):
        return f"<gamerl.ModelBundle of {self.task.name}: {len(self.task.actions)} x {len(self.task.states)} networks, from {self.origin}>"


def train_models(dataset, grid=None, folds=5, threads=0, seed=0, progress=True):
    """`game models train --data D --grid G --folds F --threads T --seed S` on a Dataset (or a
    dataset path): grid as models/grid.h's keys (None: the authors' grid), threads 0 = all cores,
    progress on stderr as the CLI shows it. Ctrl-C stops it with KeyboardInterrupt."""
    if not isinstance(dataset, Dataset):
        dataset = Dataset.load(dataset)
    if grid is not None:
        if not isinstance(grid, dict):
            raise TypeError(f"train_models: grid is a dict of models/grid.h's keys, got {type(grid).__name__}")
        check_finite(grid, "train_models")
    folds = arguments.integer(folds, "folds", "train_models", None)  # its range is the trainer's to judge, with the CLI's message
    threads = arguments.integer(threads, "threads", "train_models", None)
    seed = arguments.seed(seed, "train_models")
    progress = arguments.flag(progress, "progress", "train_models")
    return ModelBundle(_mapping().ModelBundle.train(dataset._handle, grid, folds, threads, seed, progress))


def load_models(path):
    """A bundle `game models train` (or ModelBundle.save) wrote, checked as the CLI checks one."""
    return ModelBundle(_mapping().ModelBundle.load(checked_path(path, "models")))
