"""ruda from Python: the hexapod engine on numpy batches, and run folders as numpy and pandas.

    import numpy as np, ruda
    engine = ruda.Engine(threads=2)
    results = engine.evaluate(ruda.random_genomes(seed=1, count=100))  # dict of numpy arrays
    cells = ruda.descriptors(results)["duty_factor_cell"]
    run = ruda.load_run("results/forward-20260101-120000")  # archive, tables, config, summary
"""

import os as _os

from ._ruda import (
    GENOME_LOWER,
    GENOME_SIZE,
    GENOME_UPPER,
    __version__,
    default_model_path,
    descriptors,
    mujoco_version,
    random_genomes,
    task_scores,
    variants,
)
from ._ruda import Engine as _Engine
from .run_folder import load_run

__all__ = [
    "Engine",
    "GENOME_LOWER",
    "GENOME_SIZE",
    "GENOME_UPPER",
    "default_model_path",
    "descriptors",
    "load_run",
    "mujoco_version",
    "random_genomes",
    "task_scores",
    "variants",
]


def _packaged_model():
    # a wheel carries the model beside the package; a build tree uses the CLI's default
    path = _os.path.join(_os.path.dirname(__file__), "models", "hexapod.xml")
    return path if _os.path.isfile(path) else None


class Engine(_Engine):
    __doc__ = _Engine.__doc__

    def __init__(self, model_path=None, threads=0):
        if model_path is None:
            model_path = _packaged_model()
        super().__init__(model_path, threads)

    def __repr__(self):
        return f"ruda.Engine(model_path={self.model_path!r}, threads={self.threads})"
