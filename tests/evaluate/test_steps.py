"""``steps.npz``: every step's record round-trips (frames aside, depth predictions at float16)."""

from __future__ import annotations

import dataclasses

import numpy as np

from navrl.evaluate.steps import load_steps, save_steps


def test_episodes_round_trip(tmp_path, tiny_layout, episode_factory, tiny_walks) -> None:
    episodes = [episode_factory(tiny_layout, walk[: 10 + 5 * k], goal_steps=[3], seed=k, depth_heads=("depth_d1",
                                "depth_d2")) for k, walk in enumerate(tiny_walks[:3])]
    episodes[1].frames = np.zeros((len(episodes[1]), 8, 8, 3), dtype=np.uint8)
    path = save_steps(tmp_path / "steps.npz", episodes)
    loaded = load_steps(path)
    assert [len(e) for e in loaded] == [10, 15, 20] and [e.seed for e in loaded] == [0, 1, 2]
    for a, b in zip(episodes, loaded):
        for f in dataclasses.fields(a):
            x, y = getattr(a, f.name), getattr(b, f.name)
            if f.name == "depth_pred":
                assert set(y) == {"depth_d1", "depth_d2"}
                assert all(np.allclose(x[h], y[h], atol=1e-3) for h in x)
            elif f.name in ("frames", "fruit_states"):
                assert y is None
            elif isinstance(x, np.ndarray):
                assert np.array_equal(x, y) and x.dtype == y.dtype, f.name
            else:
                assert x == y, f.name
        assert a.goal_times_s.tolist() == b.goal_times_s.tolist()
