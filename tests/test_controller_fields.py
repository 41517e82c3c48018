"""A controller field end to end (docs/architecture.md, "Adding a controller field"): the sine's ramp."""

import json

import numpy as np
import pytest

import neubot as nb


def test_sine_ramp_is_checked_kept_in_json_and_softens_the_start():
    with pytest.raises(ValueError, match=r"SineController\.ramp must be a finite real number >= 0"):
        nb.SineController(ramp=-1.0)
    snake = nb.structures.snake(3)
    assert "ramp" not in json.dumps(snake.with_controller(nb.SineController()).to_dict())  # JSON as before
    ramped = snake.with_controller(nb.SineController(ramp=4.0))
    assert nb.Robot.from_json(ramped.to_json()).controller.ramp == 4.0
    plain = nb.simulate(snake.with_controller(nb.SineController()), duration=6.0, sample_every=0.5)
    soft = nb.simulate(ramped, duration=6.0, sample_every=0.5)
    early, late = soft.t <= 2.0, soft.t >= 4.5
    assert np.all(np.abs(soft.setpoints[early]) <= np.abs(plain.setpoints[early]) * 0.51 + 1e-12)
    assert np.array_equal(soft.setpoints[late], plain.setpoints[late])  # past the ramp, the same wave
