"""What every command-line tool of the stack does around its ``main``: one math-library thread
(``f16_plant.threads``); a bad input (``f16_plant.loading.InputError``) or an unusable path the
user gave ends it with one line and exit status 2; Ctrl-C (SIGINT, re-armed even where the
parent shell ignores it, e.g. in a background job) with one line and exit status 130; never a
traceback (issue 13)."""

from __future__ import annotations

import functools
import signal
import sys
from collections.abc import Callable

USER_PATH_ERRORS = (FileNotFoundError, PermissionError, IsADirectoryError, NotADirectoryError,
                    FileExistsError)


COMPILERS = ("numba", "llvmlite")   # a KeyboardInterrupt raised inside them is lost (see _Sigint)
RETRY_S = 0.05                      # how soon a deferred Ctrl-C is tried again, s


def _in_compiler(frame: object) -> bool:
    """True if any frame of the interrupted stack runs numba's or llvmlite's Python code."""
    while frame is not None:
        if frame.f_globals.get("__name__", "").split(".")[0] in COMPILERS:
            return True
        frame = frame.f_back
    return False


class _Sigint:
    """SIGINT (and SIGALRM retry) handler: raises KeyboardInterrupt as Python's does, except inside
    numba's or llvmlite's own code (a kernel compiling), where it waits ``RETRY_S`` and tries again.

    Raised there, the KeyboardInterrupt is lost: inside a ctypes callback (numba's LLVM object-cache
    hook) Python prints "Exception ignored" and numba then fails with "RuntimeError: no compiled
    object yet", or the job carries on (CI, stop 27). ``fired`` also covers any other swallowed
    raise: the tool still ends with "interrupted" and 130."""

    def __init__(self, unraisable: Callable) -> None:
        self.fired = False
        self.unraisable = unraisable

    def __call__(self, signum: int, frame: object) -> None:
        if signum == signal.SIGALRM and not self.fired:
            return
        self.fired = True
        if _in_compiler(frame):
            signal.setitimer(signal.ITIMER_REAL, RETRY_S)
            return
        raise KeyboardInterrupt

    def quiet_unraisable(self, args: object) -> None:
        """``sys.unraisablehook``: no "Exception ignored ... Traceback" for a swallowed Ctrl-C."""
        if not isinstance(getattr(args, "exc_value", None), KeyboardInterrupt):
            self.unraisable(args)


def _status(prog: str, main: Callable, argv: list[str] | None, sigint: _Sigint) -> int:
    """Exit status of ``main(argv)``, the one-line message of a user error or a Ctrl-C printed.

    A Ctrl-C is ``sigint.fired``, whatever became of its KeyboardInterrupt: raised as it is,
    wrapped by numba ("SystemError: CPUDispatcher(...) returned a result with an exception set"),
    followed by another error, or swallowed on the way."""
    from f16_plant.loading import InputError

    try:
        status = main(argv)
    except InputError as e:                      # a bad file, value or message: one line
        print(f"{prog}: {e}", file=sys.stderr)
        return 2
    except USER_PATH_ERRORS as e:                # a path the user gave cannot be used
        print(f"{prog}: {e.filename or ''}: {e.strerror or e}", file=sys.stderr)
        return 2
    except BaseException as e:
        if isinstance(e, SystemExit) or not (sigint.fired or isinstance(e, KeyboardInterrupt)):
            raise
        sigint.fired = True
    if sigint.fired:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    return status


def cli_entry(prog: str) -> Callable:
    """Decorator for ``main(argv=None) -> int`` of the tool ``prog``."""

    def wrap(main: Callable) -> Callable:
        @functools.wraps(main)
        def run(argv: list[str] | None = None) -> int:
            from f16_plant.threads import limit_math_threads

            limit_math_threads()
            sigint = _Sigint(sys.unraisablehook)
            previous = signal.signal(signal.SIGINT, sigint)   # even if the parent ignored it
            alarm = signal.signal(signal.SIGALRM, sigint)
            sys.unraisablehook = sigint.quiet_unraisable
            try:
                return _status(prog, main, argv, sigint)
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0.0)
                signal.signal(signal.SIGINT, previous)
                signal.signal(signal.SIGALRM, alarm)
                sys.unraisablehook = sigint.unraisable

        return run

    return wrap
