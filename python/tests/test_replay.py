"""playful.load_replay: a run's replay (--replay, docs/viewer.md) read back in numpy, against the
run's own series.csv."""

import numpy as np
import pytest

import playful


def test_load_replay_reads_back_the_run(tmp_path):
    s = playful.run("dog_barriers", simtime="11s", out=tmp_path / "run", plots=False,
                    replay=True, replay_fps=10)
    assert s["status"] == "ok"
    r = playful.load_replay(tmp_path / "run")
    assert r.frames == 111 and r.fps == 10
    assert r.manifest["program"] == "dog_barriers"
    assert len(r.modes) == 2
    shapes = len(r.manifest["shapes"])
    assert r.poses.shape == (111, shapes, 7)
    # unit quaternions, w >= 0 (to the 10-bit quantisation)
    q = r.poses[:, :, 3:]
    assert np.allclose(np.linalg.norm(q, axis=2), 1, atol=0.01)
    assert (q[:, :, 0] > -0.01).all()
    # the columns are series.csv's without C and A's entries
    run = playful.load_run(tmp_path / "run", pandas=False)
    names = [n for n in run.series.dtype.names if not n.startswith(("C[", "A["))]
    assert r.columns == names
    # the frames every 0.1 s; the series rows every 0.05 s: every other row is a frame
    series = r.series if isinstance(r.series, np.ndarray) else r.series.to_records(index=False)
    rows = run.series[::2]
    assert len(rows) == r.frames
    assert np.allclose(series["t"], rows["t"], atol=1e-3)
    for name in ("x_neck", "y_tail", "body_x", "body_z"):
        span = rows[name].max() - rows[name].min()
        assert np.allclose(series[name], rows[name], atol=span / 1023 + 1e-6), name
    # the first robot shape's position is the main body's (body_x, body_y, body_z)
    assert np.allclose(r.poses[:, 0, 0], rows["body_x"], atol=1e-3)
    c = r.matrix("C")
    assert c.shape == (111, 12, 12)
    assert np.abs(c[-1] - c[0]).max() > 1e-3
    with pytest.raises(KeyError):
        r.matrix("Q")


def test_load_replay_refuses_a_folder_without_one(tmp_path):
    with pytest.raises(FileNotFoundError):
        playful.load_replay(tmp_path)
