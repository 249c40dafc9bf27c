"""A run folder (tasks/run/run_folder.h) read into numpy and pandas."""

import json
import os

import numpy as np
import pandas as pd

from ._ruda import RUN_FILES as _FILES


def _read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def load_run(path, unfinished=False):
    """Reads a run folder written by `ruda run`.

    Returns a dict:
      config         config.json (every parameter, resolved)
      summary        summary.json (the final figures); None for an unfinished run
      progress       progress.csv as a DataFrame, one row per iteration
      archive        the final archive: {field: numpy array} from archive/*.npy (genomes,
                     descriptors, fitness, final_pose, duty_factor, ...); None when unfinished
      archive_index  archive/index.json: each field's file, shape, dtype and description
      archive_table  archive/archive.csv as a DataFrame (the scalar columns)
      path           the folder
    Raises FileNotFoundError with the CLI's message when the folder is not a finished run
    (unfinished=True reads what a run in progress has: config and progress).
    """
    path = os.fspath(path)
    config_path = os.path.join(path, _FILES["config"])
    if not os.path.isfile(config_path):
        raise FileNotFoundError(f"{path} is not a run folder (no {_FILES['config']})")
    summary_path = os.path.join(path, _FILES["summary"])
    archive_dir = os.path.join(path, _FILES["archive"])
    index_path = os.path.join(archive_dir, "index.json")
    finished = os.path.isfile(summary_path)
    if not finished and not unfinished:
        raise FileNotFoundError(f"{path} has not finished (no {_FILES['summary']})")
    run = {
        "path": path,
        "config": _read_json(config_path),
        "summary": _read_json(summary_path) if finished else None,
        "progress": None,
        "archive": None,
        "archive_index": None,
        "archive_table": None,
    }
    progress = os.path.join(path, _FILES["progress"])
    if os.path.isfile(progress):
        run["progress"] = pd.read_csv(progress)
    if os.path.isfile(index_path):
        index = _read_json(index_path)
        archive = {}
        for name, entry in index["files"].items():
            array = np.load(os.path.join(archive_dir, entry["file"]), allow_pickle=False)
            if list(array.shape) != list(entry["shape"]):
                raise ValueError(
                    f"{os.path.join(archive_dir, entry['file'])} has shape {array.shape}, "
                    f"index.json says {tuple(entry['shape'])}"
                )
            archive[name] = array
        run["archive"] = archive
        run["archive_index"] = index
        run["archive_table"] = pd.read_csv(os.path.join(archive_dir, "archive.csv"))
    elif finished and not unfinished:
        raise FileNotFoundError(
            f"{path} has no archive (archive/index.json is missing: the run has not finished, "
            "or this is not a run folder)"
        )
    return run
