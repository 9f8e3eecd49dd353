"""The numba cache guard deletes cache files when any source of the compiled packages changes."""

from f16_plant.jit_cache import check


def test_cache_files_are_deleted_when_a_source_changes_and_only_then(tmp_path):
    pkg = tmp_path / "pkg"
    (pkg / "__pycache__").mkdir(parents=True)
    src = pkg / "aero.py"
    src.write_text("X = 1\n")
    cached = [pkg / "__pycache__" / "plant.evaluate-74.py311.nbi",
              pkg / "__pycache__" / "plant.evaluate-74.py311.1.nbc"]

    def fill():
        for f in cached:
            f.write_bytes(b"machine code")

    fill()
    assert check([pkg]) is True and not any(f.exists() for f in cached)     # no stamp yet: cleared
    fill()
    assert check([pkg]) is False and all(f.exists() for f in cached)        # unchanged: kept
    src.write_text("X = 2\n")                                               # a dependency changed
    assert check([pkg]) is True and not any(f.exists() for f in cached)
    (pkg / "new_module.py").write_text("Y = 0\n")                           # a file added
    fill()
    assert check([pkg]) is True and not any(f.exists() for f in cached)
