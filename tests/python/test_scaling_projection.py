"""The scaling benchmark's arithmetic (experiments/bench/scaling.py): each stage's work units
from a config, and the projection of a run's stage seconds to K ranks, against hand
computations, so the table in docs/results.md says what its header says."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "experiments", "bench"))
import scaling  # noqa: E402

CONFIG = {
    "source_hours": 2, "target_episodes": 100, "folds": 2, "search_trials": 3, "search_fes": 50,
    "grid": {"hidden_layers": [[20], [4, 4]], "activations": ["tanh", "relu"], "learning_rates": [0.1], "epochs": [5, 10], "refit_restarts": 1},
    "searchers": {"game": {}, "exact-actions": {"fes": 10}},
    "transfer_trials": 6, "max_hours": 1.5,
}


class WorkUnits(unittest.TestCase):
    def test_a_network_counts_its_weights_and_biases(self):
        self.assertEqual(scaling.network_weights([20], 19), 20 * 20 + 21)
        self.assertEqual(scaling.network_weights([4, 4], 3), 4 * 4 + 5 * 4 + 5)

    def test_each_stage_is_priced_by_the_work_that_drives_it(self):
        units = scaling.work_units(CONFIG, 3, target_tuples_per_action=700, source_tuples=900)
        grid = (scaling.network_weights([20], 3) + scaling.network_weights([4, 4], 3)) * 2 * 1 * (5 + 10) * (2 + 1)
        self.assertEqual(units["models"], 700 * grid)
        self.assertEqual(units["search"], (3 * 50 + 3 * 10) * 900)  # a searcher's own "fes" replaces search_fes
        self.assertEqual(units["transfer"], 6 * 1.5)
        self.assertEqual((units["datasets (source)"], units["datasets (target)"]), (2, 100))
        self.assertEqual({units[s] for s in ("agents", "summary", "report")}, {1.0})

    def test_the_grid_trains_on_at_most_its_cap_of_tuples(self):
        capped = dict(CONFIG, grid=dict(CONFIG["grid"], max_tuples_per_action=500))
        self.assertEqual(scaling.work_units(capped, 3, 700, 900)["models"], scaling.work_units(capped, 3, 500, 900)["models"])
        self.assertLess(scaling.work_units(capped, 3, 400, 900)["models"], scaling.work_units(capped, 3, 500, 900)["models"])


class Projection(unittest.TestCase):
    SECONDS = {"datasets (source)": 4.0, "search": 100.0, "transfer": 60.0, "summary": 1.0}
    JOBS = {"search": 4, "transfer": 30}

    def test_one_rank_is_the_measured_run(self):
        self.assertAlmostEqual(scaling.projected_seconds(self.SECONDS, self.JOBS, 2, 1), 165.0)

    def test_root_only_stages_stay_and_the_others_divide_until_their_jobs_run_out(self):
        # K = 2: search 4 jobs on 4 threads (100 / 2), transfer 30 on 4 (60 * 8 / 15)
        self.assertAlmostEqual(scaling.projected_seconds(self.SECONDS, self.JOBS, 2, 2), 5 + 50 + 32)
        # K = 64: each job on its own thread: search one job's 50 s, transfer 60 / 15
        self.assertAlmostEqual(scaling.projected_seconds(self.SECONDS, self.JOBS, 2, 64), 5 + 50 + 4)


if __name__ == "__main__":
    unittest.main()
