"""The noise stream: one generator, pre-drawn blocks in a fixed order, nothing drawn when off."""

from __future__ import annotations

import numpy as np
import pytest

from bt_linebot.robot.config import NoiseConfig
from bt_linebot.sim.noise import NORMALS_PER_STEP, NoiseStream


def generator(seed: int) -> np.random.Generator:
    return np.random.Generator(np.random.PCG64(seed))


def test_noise_off_draws_nothing_and_hands_out_zeros() -> None:
    rng = generator(1)
    state = rng.bit_generator.state
    stream = NoiseStream(NoiseConfig.off(), rng)
    for _ in range(10):
        normals, flips = stream.next_step()
        assert normals == [0.0] * NORMALS_PER_STEP and flips == [False] * 5
    assert rng.bit_generator.state == state


def test_values_are_scaled_per_column_and_reproducible_across_blocks() -> None:
    noise = NoiseConfig(motor=0.1, slip=0.0, line_flip=0.5, range_sigma=0.01)
    a = NoiseStream(noise, generator(3), block_steps=64)
    b = NoiseStream(noise, generator(3), block_steps=64)
    rows_a = [a.next_step() for _ in range(200)]  # crosses three block boundaries
    rows_b = [b.next_step() for _ in range(200)]
    assert rows_a == rows_b
    normals = np.array([n for n, _ in rows_a])
    assert np.all(normals[:, 2:4] == 0.0)  # slip off
    assert normals[:, 0].std() == pytest.approx(0.1, rel=0.2)
    assert normals[:, 4].std() == pytest.approx(0.01, rel=0.2)
    flips = np.array([f for _, f in rows_a])
    assert flips.mean() == pytest.approx(0.5, abs=0.05)
    c = NoiseStream(noise, generator(4), block_steps=64)
    assert [c.next_step() for _ in range(200)] != rows_a
