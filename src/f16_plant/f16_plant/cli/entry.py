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


def _interrupted(e: BaseException) -> bool:
    """A KeyboardInterrupt, also when it arrived inside a numba-compiled call (numba re-raises it
    as "SystemError: CPUDispatcher(...) returned a result with an exception set")."""
    while e is not None:
        if isinstance(e, KeyboardInterrupt):
            return True
        e = e.__cause__ or e.__context__
    return False


def cli_entry(prog: str) -> Callable:
    """Decorator for ``main(argv=None) -> int`` of the tool ``prog``."""

    def wrap(main: Callable) -> Callable:
        @functools.wraps(main)
        def run(argv: list[str] | None = None) -> int:
            from f16_plant.threads import limit_math_threads

            limit_math_threads()
            signal.signal(signal.SIGINT, signal.default_int_handler)  # even if the parent ignored it
            from f16_plant.loading import InputError

            try:
                return main(argv)
            except InputError as e:                      # a bad file, value or message: one line
                print(f"{prog}: {e}", file=sys.stderr)
                return 2
            except USER_PATH_ERRORS as e:                # a path the user gave cannot be used
                print(f"{prog}: {e.filename or ''}: {e.strerror or e}", file=sys.stderr)
                return 2
            except (KeyboardInterrupt, SystemError) as e:
                if not _interrupted(e):
                    raise
                print(f"{prog}: interrupted", file=sys.stderr)
                return 130

        return run

    return wrap
