"""Tests of quatbook.scenes.animation: both motions join the same poses by different paths."""

import numpy as np

import quatbook as qb
from quatbook.scenes import animation


def test_animation_paths_share_their_ends_and_differ_between():
    g = animation.paths()
    assert qb.angle_between(g["slerp"][0], g["euler"][0]) < 1e-9
    assert qb.angle_between(g["slerp"][-1], g["euler"][-1]) < 1e-9
    assert qb.angle_between(g["slerp"][len(g["t"]) // 2], g["euler"][len(g["t"]) // 2]) > 0.1


def test_animation_slerp_turns_at_a_constant_rate_and_euler_does_not():
    g = animation.paths()
    s = qb.angle_between(g["slerp"][:-1], g["slerp"][1:])
    e = qb.angle_between(g["euler"][:-1], g["euler"][1:])
    np.testing.assert_allclose(s, s.mean(), atol=1e-9)
    assert np.ptp(e) / e.mean() > 0.05


def test_animation_frames_change(tmp_path):
    anim = animation.SideBySide(n=4, window_size=(240, 160), anti_aliasing=False)
    frames = animation.render_frames(anim)
    anim.close()
    assert len(frames) == 4
    assert np.abs(frames[0].astype(int) - frames[-1].astype(int)).max() > 50
