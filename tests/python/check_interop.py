"""Checks, in Python with nothing of ours, that GAME's files load with plain torch.

usage: check_interop.py MODELS.pt DATASET.pt EXPECTED.pt
EXPECTED.pt (torch.load-able) holds what C++ computed and wrote:
  inputs [B, m], predictions [v, B, m] (the C++ TransitionBank on inputs), and the dataset's
  states, actions, next_states, rewards, terminated exactly as C++ built them.
Exit 0 when everything agrees (predictions within 1e-5, dataset tensors exactly), else 1.
"""
import json
import sys

import torch


def main(models_path, dataset_path, expected_path):
    expected = torch.load(expected_path)  # the calling test's own file (torch::pickle_save, type-tagged), trusted
    extra = {"meta.json": "", "report.json": ""}
    module = torch.jit.load(models_path, _extra_files=extra)
    meta = json.loads(extra["meta.json"])
    report = json.loads(extra["report.json"])
    problems = []
    if meta.get("format") != "game.transition_bank":
        problems.append(f"meta.format is {meta.get('format')!r}")
    if "networks" not in report:
        problems.append("report.json has no networks")
    predictions = module(expected["inputs"])
    v, m = len(meta["actions"]), len(meta["state_variables"])
    if tuple(predictions.shape) != (v, expected["inputs"].shape[0], m):
        problems.append(f"forward gave shape {tuple(predictions.shape)}, expected {(v, expected['inputs'].shape[0], m)}")
    else:
        error = (predictions - expected["predictions"]).abs().max().item()
        if error > 1e-5:
            problems.append(f"predictions differ from C++ by {error}")

    data = torch.load(dataset_path, weights_only=True)  # as the README tells users: a dataset is data, no pickle code runs
    data_meta = json.loads(data["meta"])
    if data_meta.get("format") != "game.transitions":
        problems.append(f"dataset meta.format is {data_meta.get('format')!r}")
    for key in ("states", "actions", "next_states", "rewards", "terminated"):
        if data[key].dtype != expected[key].dtype or not torch.equal(data[key], expected[key]):
            problems.append(f"dataset field {key} does not round-trip exactly")

    for p in problems:
        print("check_interop:", p)
    print("check_interop: ok" if not problems else "check_interop: FAILED")
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
