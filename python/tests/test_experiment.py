"""playful.Experiment: the bundled programs built from Python, stepped, looked into, rendered,
saved and restored; bit for bit the programs' own runs."""

import json
import math

import numpy as np
import pytest

import playful
from conftest import brain_kind_key, cli_error, run_program, state

PROGRAMS = [
    "crawler", "dog_barriers", "hexapod", "hippodog", "long_snake", "one_dim", "snake",
    "sphere", "stamper", "wheeled",
]
WORLD_PROGRAMS = [p for p in PROGRAMS if p != "one_dim"]


def test_programs_lists_every_bundled_program():
    assert playful.programs() == PROGRAMS
    info = playful.program_info("dog_barriers")
    assert info["default_simtime"] == "10m" and info["has_world"]
    assert playful.program_info("one_dim")["has_world"] is False


def test_params_is_the_params_listing(bin_dir):
    listing = playful.params("sphere", set={"world.gravity": 9.81})
    assert {"name", "value", "type", "default", "range", "unit", "description"} <= set(listing[0])
    by_name = {p["name"]: p for p in listing}
    assert by_name["world.gravity"]["value"] == "9.81"
    # the same lines as --params prints: "name = value  (type, default ..., range ..., unit ...)"
    printed = run_program(bin_dir, "sphere", "--params", "--set", "world.gravity=9.81").stdout
    lines = printed.strip().splitlines()
    assert len(lines) == len(listing)
    for line, p in zip(lines, listing):
        assert line == (
            f"{p['name']} = {p['value']}  ({p['type']}, default {p['default']}, range "
            f"{p['range']}, unit {p['unit']})  {p['description']}"
        )


@pytest.mark.parametrize("name", WORLD_PROGRAMS)
def test_every_program_is_an_experiment(name):
    e = playful.Experiment(name, seed=3)
    n, m = len(e.sensor_names), len(e.motor_names)
    e.step(3)
    assert e.steps == 3 and e.program == name and e.seed == 3
    assert e.time == pytest.approx(3 * e.control_period)
    for a, size in ((e.sensors, n), (e.noisy_sensors, n), (e.motors, m)):
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (size,)
    assert e.position.shape == (3,)


def test_shapes_dtypes_and_copies():
    e = playful.Experiment("sphere", seed=2, set={"world.gravity": 9.81})
    e.step(50)
    n, m = len(e.sensor_names), len(e.motor_names)
    assert (n, m) == (6, 3)
    assert e.brain.kind == "homeokinesis"
    C, A = e.brain.C, e.brain.A
    assert C.shape == (m, n) and A.shape == (n, m)
    assert C.dtype == np.float64 and A.dtype == np.float64
    assert e.brain.h.shape == (m,) and e.brain.S.shape == (n, n) and e.brain.b.shape == (n,)
    # copies: changing them changes nothing inside
    C[:] = 123.0
    assert not np.any(e.brain.C == 123.0)
    x = e.sensors
    x[:] = 7.0
    assert not np.any(e.sensors == 7.0)
    with pytest.raises(AttributeError):
        e.brain.M  # DEP's inverse model: not a homeokinetic brain's
    assert json.loads(e.brain.state_json())


def test_inspectables_are_the_series_columns(bin_dir, tmp_path):
    e = playful.Experiment("sphere", seed=2)
    e.step(20)
    d = e.inspectables()
    header = None
    p = run_program(bin_dir, "sphere", "--simtime", "1steps", "--quiet", "--no-plots",
                    "--out", str(tmp_path))
    assert p.returncode == 0, p.stderr
    header = (tmp_path / "series.csv").read_text().splitlines()[0].split(",")
    assert list(d) == header == list(e.columns)
    assert d["t"] == e.time
    assert d["x_" + e.sensor_names[0]] == e.sensors[0]
    assert d["y_" + e.motor_names[2]] == e.motors[2]
    assert {"E", "xi_norm", "feedback", "C[0][0]", "A[0][0]", "body_x", "ring"} <= set(d)
    assert math.isfinite(d["E"])


def test_record_returns_rows_of_the_series(tmp_path):
    e = playful.Experiment("crawler", seed=1)
    rows = e.record(40, every=10, pandas=False)
    assert rows.shape == (4,) and rows.dtype.names == tuple(e.columns)
    assert rows["t"][-1] == e.time
    assert np.all(np.diff(rows["t"]) > 0)
    with pytest.raises(ValueError):
        e.record(10, every=0)


def test_pandas_record():
    pd = pytest.importorskip("pandas")
    e = playful.Experiment("crawler", seed=1)
    df = e.record(30, every=3)
    assert isinstance(df, pd.DataFrame) and df.shape == (10, len(e.columns))
    assert df["t"].iloc[-1] == e.time


def test_bad_parameters_are_value_errors_with_the_command_line_message(bin_dir):
    cases = [
        {"world.gravity": -1.0},
        {"world.nope": 1},
        {"brain.homeokinesis.epsC": "abc"},
        {"world.step": 0.01},  # renamed
    ]
    for settings in cases:
        (key, value), = settings.items()
        text = playful._text(value)
        expected = cli_error(bin_dir, "sphere", "--set", f"{key}={text}")
        with pytest.raises(ValueError) as err:
            playful.Experiment("sphere", seed=1, set=settings)
        assert str(err.value) == expected
    with pytest.raises(ValueError, match="unknown program 'nope'"):
        playful.Experiment("nope")
    with pytest.raises(ValueError, match="one_dim has no physics world"):
        playful.Experiment("one_dim")
    with pytest.raises(TypeError):
        playful.Experiment("sphere", set={"world.gravity": object()})
    with pytest.raises(ValueError):
        playful.Experiment("sphere").step(-1)


def test_diverged_names_the_time_and_the_body(bin_dir, tmp_path):
    settings = {"world.max_speed": 0.05}
    e = playful.Experiment("crawler", seed=1, set=settings)
    with pytest.raises(playful.Diverged) as err:
        e.step(1000)
    d = err.value
    assert isinstance(d, RuntimeError)
    assert d.body and d.body.startswith("crawler")
    assert d.time == pytest.approx(e.time)
    # the command line's message for the same run
    p = run_program(bin_dir, "crawler", "--set", "world.max_speed=0.05", "--simtime", "1000steps",
                    "--quiet", "--no-plots", "--out", str(tmp_path))
    assert p.returncode == 3
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert str(d) == summary["message"]
    # a diverged experiment refuses to go on
    with pytest.raises(playful.Diverged):
        e.step(1)


def test_save_restore_is_bit_for_bit(tmp_path):
    a = playful.Experiment("dog_barriers", seed=4, set={"brain.homeokinesis.epsC": 0.05})
    a.step(150)  # past the hold (1 s at 0.02 s per step is 50 steps)
    a.save(tmp_path / "a.json")
    a.step(100)
    b = playful.Experiment("dog_barriers", seed=4, set={"brain.homeokinesis.epsC": 0.05})
    b.restore(tmp_path / "a.json")
    assert b.steps == 150
    b.step(100)
    assert np.array_equal(a.sensors, b.sensors) and np.array_equal(a.motors, b.motors)
    assert np.array_equal(a.brain.C, b.brain.C) and np.array_equal(a.brain.A, b.brain.A)
    a.save(tmp_path / "a2.json")
    b.save(tmp_path / "b2.json")
    assert (tmp_path / "a2.json").read_text() == (tmp_path / "b2.json").read_text()


def test_restore_checks_program_seed_and_parameters(tmp_path):
    a = playful.Experiment("sphere", seed=1)
    a.step(5)
    a.save(tmp_path / "s.json")
    with pytest.raises(ValueError, match="--seed 1"):
        playful.Experiment("sphere", seed=2).restore(tmp_path / "s.json")
    with pytest.raises(ValueError, match="world.gravity"):
        playful.Experiment("sphere", seed=1, set={"world.gravity": 3}).restore(tmp_path / "s.json")
    with pytest.raises(ValueError, match="written by 'sphere'"):
        playful.Experiment("wheeled", seed=1).restore(tmp_path / "s.json")
    with pytest.raises(ValueError, match="no such file"):
        a.restore(tmp_path / "missing.json")


def test_python_run_is_the_programs_run_bit_for_bit(bin_dir, tmp_path):
    # the program's checkpoint after 400 steps against the Experiment's after as many
    args = ["--seed", "2", "--set", "world.gravity=9.81", "--set", "brain.homeokinesis.epsC=0.05",
            "--quiet", "--no-plots"]
    p = run_program(bin_dir, "sphere", *args, "--simtime", "400steps",
                    "--checkpoint-every", "400steps", "--out", str(tmp_path / "cli"))
    assert p.returncode == 0, p.stderr
    e = playful.Experiment("sphere", seed=2,
                           set={"world.gravity": 9.81, "brain.homeokinesis.epsC": 0.05})
    e.step(400)
    e.save(tmp_path / "py.json")
    cli = state(tmp_path / "cli" / "checkpoint.json")
    assert state(tmp_path / "py.json") == cli
    assert e.sensors.tolist() == cli["experiment"]["x"]


def test_program_resumes_what_python_saved_and_python_what_the_program_saved(bin_dir, tmp_path):
    settings = {"world.gravity": 9.81}
    args = ["--seed", "5", "--set", "world.gravity=9.81", "--quiet", "--no-plots"]
    e = playful.Experiment("wheeled", seed=5, set=settings)
    e.step(200)
    e.save(tmp_path / "py200.json")
    e.step(200)
    e.save(tmp_path / "py400.json")
    # the program continues the Python state from step 200 to 400
    p = run_program(bin_dir, "wheeled", *args, "--simtime", "400steps", "--resume",
                    str(tmp_path / "py200.json"), "--checkpoint-every", "200steps",
                    "--out", str(tmp_path / "resumed"))
    assert p.returncode == 0, p.stderr
    assert state(tmp_path / "resumed" / "checkpoint.json") == state(tmp_path / "py400.json")
    # Python continues the program's checkpoint at 200
    p = run_program(bin_dir, "wheeled", *args, "--simtime", "200steps", "--checkpoint-every",
                    "200steps", "--out", str(tmp_path / "cli"))
    assert p.returncode == 0, p.stderr
    f = playful.Experiment("wheeled", seed=5, set=settings)
    f.restore(tmp_path / "cli" / "checkpoint.json")
    f.step(200)
    f.save(tmp_path / "f400.json")
    assert state(tmp_path / "f400.json") == state(tmp_path / "py400.json")


def test_python_controller_reproduces_the_sine_brain(bin_dir):
    kind = brain_kind_key("crawler")
    sine = playful.Experiment("crawler", seed=7, set={kind: "sine"})
    listing = {p["name"]: p["value"] for p in playful.params("crawler")}
    amplitude = float(listing["brain.sine.amplitude"])
    period = float(listing["brain.sine.period"])
    shift = float(listing["brain.sine.phase_shift"])

    # the rule of control::SineController, written in Python
    t = 0
    seen = []

    def wave(x):
        nonlocal t
        seen.append(x.copy())
        phase = 2 * math.pi * t / period
        t += 1
        return [amplitude * math.sin(phase + i * shift) for i in range(2)]

    py = playful.Experiment("crawler", seed=7)
    py.set_controller(wave)
    assert py.python_controller
    sine.step(300)
    py.step(300)
    assert len(seen) == 300 and seen[-1].shape == (len(py.sensor_names),)
    assert np.array_equal(py.motors, sine.motors)
    assert np.array_equal(py.sensors, sine.sensors)
    assert np.array_equal(py.position, sine.position)
    # the inspectables are the Python controller's (none) while it drives
    assert "E" not in py.inspectables()
    assert list(py.inspectables()) == list(sine.inspectables())  # the sine brain has none
    # the brain takes over again
    py.set_controller(None)
    py.step(5)
    assert not py.python_controller and "E" in py.inspectables()


def test_python_controller_errors():
    e = playful.Experiment("crawler", seed=1)
    e.set_controller(lambda x: [0.0])  # two motors
    with pytest.raises(ValueError, match="returned 1 values, the robot has 2 motors"):
        e.step(1)

    def boom(x):
        raise ZeroDivisionError("boom")

    e = playful.Experiment("crawler", seed=1)
    e.set_controller(boom)
    with pytest.raises(ZeroDivisionError, match="boom"):
        e.step(3)
    e = playful.Experiment("crawler", seed=1)
    e.set_controller(lambda x: [math.nan, 0.0])
    with pytest.raises(playful.Diverged, match="not finite"):
        e.step(1)
    with pytest.raises(TypeError):
        e.set_controller(3)
    # values beyond [-1, 1] are clipped
    e = playful.Experiment("crawler", seed=1)
    e.set_controller(lambda x: np.array([5.0, -5.0]))
    e.step(2)
    assert e.motors.tolist() == [1.0, -1.0]


def test_python_reward_reproduces_the_speed_reward():
    settings = {"reward.average": 0.05, "reward.scale": 0.5}
    builtin = playful.Experiment("sphere", seed=3, set={**settings, "reward.kind": "speed"})
    py = playful.Experiment("sphere", seed=3, set=settings)
    assert not py.rewarded and "reward" not in py.columns

    # the speed reward of sim::make_reward, written in Python
    seen = []

    def speed(e):
        seen.append(e.time)
        v = e.velocity
        return math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / 0.5 - 1

    py.set_reward(speed)
    assert py.rewarded and py.columns == builtin.columns
    builtin.step(400)
    py.step(400)
    assert len(seen) == 400 and seen[-1] == py.time
    assert py.reward == builtin.reward and py.learning_factor == builtin.learning_factor
    assert py.learning_factor != 1.0
    assert np.array_equal(py.brain.C, builtin.brain.C)
    assert np.array_equal(py.position, builtin.position)
    assert py.inspectables() == builtin.inspectables()
    # None goes back to the configured reward: here none, and the factor to 1
    py.set_reward(None)
    assert not py.rewarded and py.learning_factor == 1.0 and "reward" not in py.columns
    py.step(5)
    assert py.reward == 0.0


def test_behaviour_memory_is_read_back():
    plain = playful.Experiment("sphere", seed=2, set={"reward.kind": "speed"})
    assert plain.memory is None
    settings = {"reward.kind": "speed", "reward.scale": 1.0, "memory.enabled": True,
                "memory.window": 50, "memory.warmup": 3, "memory.gain": 1.0}
    e = playful.Experiment("sphere", seed=2, set=settings)
    e.step(6000)
    m = e.memory
    assert m["windows"] == 120
    assert 0 < m["snapshots"] <= 8 and m["kept"] >= m["snapshots"]
    assert len(m["values"]) == m["snapshots"]
    assert m["replay_windows"] > 0 and m["deviation"] > 0
    assert "memory_replay" in e.columns and "memory_gain" in e.columns
    # the memory needs a reward
    with pytest.raises(ValueError, match="needs a reward"):
        playful.Experiment("sphere", seed=2, set={"memory.enabled": True})


def test_python_reward_errors():
    e = playful.Experiment("sphere", seed=1)
    with pytest.raises(TypeError):
        e.set_reward(3)
    e.set_reward(lambda e: math.nan)
    with pytest.raises(playful.Diverged, match="reward: the Python reward is not finite"):
        e.step(1)

    def boom(e):
        raise ZeroDivisionError("boom")

    e = playful.Experiment("sphere", seed=1)
    e.set_reward(boom)
    with pytest.raises(ZeroDivisionError, match="boom"):
        e.step(2)
    # stepping from inside the reward is refused
    e = playful.Experiment("sphere", seed=1)
    e.set_reward(lambda x: x.step(1) and 0.0)
    with pytest.raises(RuntimeError, match="already in use"):
        e.step(1)


def test_python_teacher_reproduces_the_shift_coupling():
    coupled = playful.Experiment("snake", seed=4, set={
        "guide.coupling": "shift", "guide.shift": 1, "guide.gain": 2.0,
        "brain.homeokinesis.c0": 1.2})
    py = playful.Experiment("snake", seed=4, set={"brain.homeokinesis.c0": 1.2})
    m = len(py.motor_names)

    # control::MotorCoupling's shift by 1 at threshold 0.4, written in Python
    def shift(e):
        y = e.motors
        return [y[(i + 1) % m] if abs(y[(i + 1) % m]) >= 0.4 else y[i] for i in range(m)]

    py.set_teacher(shift, gain=2.0)
    coupled.step(300)
    py.step(300)
    assert py.teaching_gain == coupled.teaching_gain == 2.0
    assert np.array_equal(np.clip(py.teaching_target, -0.95, 0.95), coupled.teaching_target)
    assert np.array_equal(py.brain.C, coupled.brain.C)
    assert np.array_equal(py.motors, coupled.motors)
    # the teaching made a difference: an untaught twin learned otherwise
    untaught = playful.Experiment("snake", seed=4, set={"brain.homeokinesis.c0": 1.2})
    untaught.step(300)
    assert not np.array_equal(untaught.brain.C, coupled.brain.C)
    # None from the function: no teaching that step
    py.set_teacher(lambda e: None)
    py.step(1)
    assert py.teaching_gain == 0.0


def test_python_teacher_errors():
    e = playful.Experiment("crawler", seed=1)
    with pytest.raises(TypeError):
        e.set_teacher(3)
    with pytest.raises(ValueError, match="gain"):
        e.set_teacher(lambda e: [0.0, 0.0], gain=-1)
    e.set_teacher(lambda e: [0.0])
    with pytest.raises(ValueError, match="returned 1 values, the robot has 2 motors"):
        e.step(2)
    e = playful.Experiment("crawler", seed=1)
    e.set_teacher(lambda e: [math.nan, 0.0])
    with pytest.raises(playful.Diverged, match="not finite"):
        e.step(2)


def test_dep_brain_has_its_matrices():
    kind = brain_kind_key("sphere")
    e = playful.Experiment("sphere", seed=1, set={kind: "dep"})
    e.step(10)
    assert e.brain.kind == "dep"
    assert e.brain.C.shape == (3, 6) and e.brain.M.shape == (3, 6)
    with pytest.raises(AttributeError):
        e.brain.A


def test_render_is_a_headless_frame():
    e = playful.Experiment("sphere", seed=1)
    e.step(10)
    image = e.render(320, 240)
    assert image.dtype == np.uint8 and image.shape == (240, 320, 3)
    assert image.std() > 5  # a scene, not a blank
    big = e.render()
    assert big.shape == (480, 640, 3)
    assert e.render(320, 240).shape == (240, 320, 3)


def test_save_png_writes_the_frame(tmp_path):
    # a PNG file (its 8-byte signature) of the frame's size (in its IHDR chunk); a frame that is
    # not (height, width, 3) is a ValueError
    e = playful.Experiment("sphere", seed=1)
    image = e.render(64, 48)
    path = tmp_path / "frame.png"
    playful.save_png(str(path), image)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert int.from_bytes(data[16:20], "big") == 64 and int.from_bytes(data[20:24], "big") == 48
    with pytest.raises(ValueError):
        playful.save_png(str(path), image[:, :, 0])


def test_threads_step_one_experiment_at_a_time_and_stay_deterministic():
    import threading

    a = playful.Experiment("dog_barriers", seed=1)
    b = playful.Experiment("dog_barriers", seed=1)
    threads = [threading.Thread(target=x.step, args=(1500,)) for x in (a, b)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    alone = playful.Experiment("dog_barriers", seed=1).step(1500)
    assert np.array_equal(a.sensors, alone.sensors) and np.array_equal(b.sensors, alone.sensors)
    # a controller may step another experiment, not its own
    inner = playful.Experiment("crawler", seed=2)
    outer = playful.Experiment("crawler", seed=1)
    outer.set_controller(lambda x: (inner.step(1), [0.1, 0.2])[1])
    outer.step(20)
    assert inner.steps == 20
    outer.set_controller(lambda x: outer.step(1))
    with pytest.raises(RuntimeError, match="already in use"):
        outer.step(1)
