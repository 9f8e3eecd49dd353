"""One math-library thread per process. The stack's matrices are tiny (< 40 states): a
multi-threaded BLAS only spins. Measured (issue 12): the FCS frame costs 107 us with one
OpenBLAS thread and 946 us with the default threads on a loaded 2-core machine. Every CLI and
ROS node calls ``limit_math_threads`` first; child processes also get the environment variables
(``THREAD_ENV``), which act in a fresh interpreter."""

from __future__ import annotations

THREAD_ENV = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
_limits = None


def limit_math_threads(n: int = 1) -> None:
    """Limit BLAS / OpenMP thread pools already loaded in this process to ``n`` threads
    (``threadpoolctl``), for the life of the process, and the pools loaded later too: the
    variables of ``THREAD_ENV`` are set to ``n`` in this process's environment, which a library
    reads when it loads (scipy.optimize's OpenBLAS, imported at the first trim, came up with 2
    threads on a 2-core machine without them)."""
    global _limits
    if _limits is None:
        import os

        from threadpoolctl import threadpool_limits

        for k in THREAD_ENV:
            os.environ[k] = str(n)

        _limits = threadpool_limits(limits=n)


def math_threads() -> dict[str, int]:
    """{library: threads} of the loaded BLAS / OpenMP pools (for tests and the bench)."""
    from threadpoolctl import threadpool_info

    return {f"{i['internal_api']}:{i.get('filepath', '')}": int(i["num_threads"]) for i in threadpool_info()}
