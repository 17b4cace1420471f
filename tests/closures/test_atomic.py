"""closures.atomic.atomic_output: rename on success, untouched target and no debris on error."""

import pytest

from closures.atomic import atomic_output


def test_success_renames_and_temporary_is_invisible_to_globs(tmp_path):
    target = tmp_path / "sub" / "point.json"
    with atomic_output(target) as tmp:
        assert tmp.parent == target.parent and tmp.suffix == ".tmp" and tmp != target
        tmp.write_bytes(b"new")
        assert list(target.parent.glob("*.json")) == []  # a reader never sees it half-written
    assert target.read_bytes() == b"new"
    assert [p.name for p in target.parent.iterdir()] == ["point.json"]
    with atomic_output(tmp_path / "v.npy", keep_suffix=True) as tmp:
        assert tmp.name.endswith(".tmp.npy")
        tmp.write_bytes(b"x")


def test_failure_leaves_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "result.json"
    target.write_text("old")
    with pytest.raises(RuntimeError), atomic_output(target, fsync=True) as tmp:
        tmp.write_text("half")
        raise RuntimeError("interrupted")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["result.json"]
