"""Particle systems from Python (kernel/procedural/particles.h, python/bind_particles.cpp)."""
import math

import numpy as np
import pytest

import gestalt


def test_a_thrown_particle_follows_the_parabola():
    e = gestalt.ParticleEmitter(burst=1, center=(0, 0, 1), direction=(3, 0, 4), speed=5.0, lifetime=2.0)
    s = gestalt.ParticleSystem([e], step=0.01)
    p, v = s.at(0, 0, 0.7)
    # x0 + v0 t + g t^2 / 2 with v0 = (3, 0, 4)
    assert np.allclose(p, [3 * 0.7, 0, 1 + 4 * 0.7 - 0.5 * 9.81 * 0.49], rtol=0, atol=1e-12)
    assert np.allclose(v, [3, 0, 4 - 9.81 * 0.7], rtol=0, atol=1e-12)
    assert s.at(0, 0, 2.0) is None


def test_a_frame_alone_is_bitwise_the_frame_in_sequence_and_bounces_stay_above_the_ground():
    ground = gestalt.Mesh([[-9, -9, 0], [9, -9, 0], [9, 9, 0], [-9, 9, 0]], [[0, 1, 2], [0, 2, 3]])
    e = gestalt.ParticleEmitter(shape="box", center=(0, 0, 1), half_extent=(0.5, 0.5, 0.2), rate=500, stop=1,
                                spread=0.5, speed=2, speed_jitter=0.5, lifetime=2, lifetime_jitter=0.5)
    make = lambda: gestalt.ParticleSystem([e], drag=0.2, swirl=0.3, restitution=0.7, colliders=[ground], seed=11)
    s = make()
    frames = [s.frame(t, shutter=0.04) for t in np.arange(0.1, 2.0, 0.1)]
    alone = make().frame(frames[12].time, shutter=0.04)
    assert np.array_equal(alone.positions, frames[12].positions)
    assert alone.indices == frames[12].indices
    assert all(np.array_equal(a, b) for a, b in zip(alone.streaks, frames[12].streaks))
    assert min(float(f.positions[:, 2].min()) for f in frames if len(f)) >= 0.0
    assert any(float(f.velocities[:, 2].max()) > 0 for f in frames[8:])  # some bounced up
    assert len(frames[5]) == 300  # 500 / s for 0.6 s, none dead before 1 s


def test_children_burst_at_the_parents_death_and_geometry_and_pictures_come_out(tmp_path):
    shell = gestalt.ParticleEmitter(burst=2, speed=10, lifetime=1.0)
    stars = gestalt.ParticleEmitter(parent=0, burst=40, spread=math.pi, speed=3, lifetime=1.0)
    s = gestalt.ParticleSystem([shell, stars], drag=0.5)
    assert s.count(1) == 80
    f = s.frame(1.5, shutter=0.1)
    assert len(f) == 80 and set(f.emitters) == {1}
    spheres = f.spheres(0.05, gestalt.Tolerance.chordal_only(0.01))
    assert spheres.mesh.triangle_count % 80 == 0
    for name in ("f.png", "f.svg"):
        gestalt.render_particles(f, tmp_path / name, box=((-5, -5, 0), (5, 5, 10)), view="front", size=(160, 120))
    image = gestalt.read_png(tmp_path / "f.png")
    assert image.shape == (120, 160, 4) and image[:, :, 0].max() > 0
    assert "emitter-1" in (tmp_path / "f.svg").read_text()


def test_bad_options_raise_invalid_input_naming_them():
    with pytest.raises(gestalt.InvalidInput, match="shape"):
        gestalt.ParticleEmitter(shape="cone")
    with pytest.raises(gestalt.InvalidInput, match="emitter 0: lifetime"):
        gestalt.ParticleSystem([gestalt.ParticleEmitter(lifetime=0)])
    with pytest.raises(gestalt.InvalidInput, match="restitution"):
        gestalt.ParticleSystem([gestalt.ParticleEmitter()], restitution=2)
