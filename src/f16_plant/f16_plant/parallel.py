"""Worker processes for the offline batch jobs (design, clearance, sweeps): spawned
interpreters with single-threaded math libraries."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor

from f16_plant.threads import THREAD_ENV


@contextlib.contextmanager
def process_pool(jobs: int):
    """Worker processes with single-threaded BLAS: the matrices are tiny (< 40 states), and N
    processes each running a multi-threaded OpenBLAS on N cores run 3x slower (measured: 68 s vs
    20 s for the default envelope on 2 cores). The variables only act in a fresh interpreter,
    hence 'spawn', and they stay set while the pool may start workers."""
    saved = {k: os.environ.get(k) for k in THREAD_ENV}
    os.environ.update(THREAD_ENV)
    try:
        with ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn")) as ex:
            yield ex
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
