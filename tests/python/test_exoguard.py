"""The exoguard Python module against the command line (labels: python). Run by ctest with
PYTHONPATH=build/python; EXOGUARD_CLI is the exoguard program and EXOGUARD_SOURCE_DIR the repository."""
import json
import os
import subprocess

import numpy as np
import pytest

import exoguard
from exoguard import envs

CLI = os.environ["EXOGUARD_CLI"]
SOURCE = os.environ["EXOGUARD_SOURCE_DIR"]
WALKER = os.path.join(SOURCE, "trained", "walk")


def cli(*args, expect=0):
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    assert r.returncode == expect, r.stderr
    return r


def test_model_describe_is_the_cli_json():
    ours = exoguard.Model(profile="older", exo="sagittal").describe()
    theirs = json.loads(cli("model", "--human-profile", "older", "--exo", "sagittal", "--json").stdout)
    assert ours == theirs
    assert ours["human_profile"]["profile"] == "older"
    assert ours["exo"] == "sagittal" and ours["dof"] == 29


def test_bad_arguments_raise_value_error_with_the_library_message():
    with pytest.raises(ValueError, match="exo"):
        exoguard.Model(exo="knee")
    with pytest.raises(exoguard.InputError):
        exoguard.Model(profile="middle")
    missing = "/nonexistent/walker"
    msg = cli("simulate", "--policy", missing, "--duration", "0.1", expect=2).stderr.strip()
    with pytest.raises(ValueError) as e:
        exoguard.Walker(missing)
    assert msg == "exoguard: error: " + str(e.value)
    with pytest.raises(ValueError, match="assist = 2"):
        envs.Walk(assist=2.0)
    env = envs.Walk()
    with pytest.raises(ValueError, match="before reset"):
        env.step(np.zeros(env.action_space.shape))
    env.reset(seed=1)
    with pytest.raises(ValueError, match="action has 3 entries"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)


def test_walk_env_is_deterministic_for_a_seed():
    a, b = envs.Walk(), envs.Walk()
    oa, _ = a.reset(seed=42)
    ob, _ = b.reset(seed=42)
    assert oa.shape == a.observation_space.shape == (53,)
    assert np.array_equal(oa, ob)
    rng = np.random.default_rng(3)
    for _ in range(20):
        act = 0.1 * rng.standard_normal(a.action_space.shape)
        ra, rb = a.step(act), b.step(act)
        assert np.array_equal(ra[0], rb[0]) and ra[1] == rb[1] and ra[2:4] == rb[2:4]
        if ra[2] or ra[3]:
            break
    oc, _ = envs.Walk().reset(seed=43)
    assert not np.array_equal(oa, oc)


def test_a_walk_episode_from_python_equals_the_trainers():
    """The shipped walker's mean actions on its training task, as `exoguard evaluate task` runs
    them: the same episode lengths, to the control step."""
    seeds, push_scale = 2, 1.0
    theirs = json.loads(cli("evaluate", "task", "--policy", WALKER, "--episodes", str(seeds),
                            "--seed", "1000", "--push-scale", str(push_scale), "--json").stdout)
    walker = exoguard.Walker(WALKER)
    env = envs.Walk(policy_dir=WALKER, push_scale=push_scale)
    assert env.human_profile == theirs["human_profile"] == walker.human_profile
    lengths = []
    names = ("pose", "com", "end_effector", "torque_sq")
    sums = dict.fromkeys(names + ("total",), 0.0)
    steps = 0
    for e in range(seeds):
        obs, _ = env.reset(seed=1000 + e)
        n, done = 0, False
        while not done:
            obs, reward, terminated, truncated, info = env.step(walker.act(obs))
            for k in names:
                sums[k] += info["reward_terms"][k]
            sums["total"] += reward
            n += 1
            done = terminated or truncated
        lengths.append(n * env.step_seconds)
        steps += n
    assert lengths == theirs["episode_s"]
    # Every step's reward terms, summed in the command's order: equal to the last bit.
    assert {k: v / steps for k, v in sums.items()} == theirs["reward_terms_mean_per_step"]


def test_chosen_pushes_replace_the_drawn_ones():
    walker = exoguard.Walker(WALKER)
    env = envs.Walk(policy_dir=WALKER, push_scale=0.0)
    def run(options):
        obs, _ = env.reset(seed=5, options=options)
        for _ in range(60):
            obs, _, terminated, truncated, _ = env.step(walker.act(obs))
            if terminated or truncated:
                return True
        return False
    assert not run(None) and not run({"pushes": []})
    assert run({"pushes": [{"magnitude": 3000, "direction": 0, "start": 0.5, "duration": 0.04}]})
    with pytest.raises(ValueError, match="push start"):
        env.reset(seed=5, options={"pushes": [{"magnitude": 10, "direction": 0, "start": 50, "duration": 0.04}]})
    with pytest.raises(ValueError, match="unknown keys"):
        env.reset(seed=5, options={"push": []})


DEVICE = os.path.join(SOURCE, "trained", "recovery-imu+encoder-sagittal")


def run_recovery_episode(env, device, seed):
    obs, _ = env.reset(seed=seed)
    rows = []
    while True:
        obs, reward, terminated, truncated, info = env.step(device.act(obs))
        rows.append((obs.copy(), reward, info["device_on"], tuple(info["applied_torques_Nm"])))
        if terminated or truncated:
            return rows, terminated, truncated, info


def test_recovery_env_with_a_shipped_device_is_deterministic_for_a_seed():
    device = exoguard.Device(DEVICE)
    assert (device.sensors, device.actuation, device.torque_limit_Nm) == ("imu+encoder", "sagittal", 30.0)
    a = envs.Recovery(WALKER, device=DEVICE)
    b = envs.Recovery(WALKER, device=DEVICE)
    # The paper's 10-D device state (IMU + hip encoders) and two sagittal hip torques.
    assert a.observation_space.shape == (10,) and a.action_space.shape == (2,)
    ra, ta, ua, ia = run_recovery_episode(a, device, seed=5)
    rb, tb, ub, ib = run_recovery_episode(b, device, seed=5)
    assert len(ra) == len(rb) and (ta, ua) == (tb, ub)
    for x, y in zip(ra, rb):
        assert np.array_equal(x[0], y[0]) and x[1:] == y[1:]
    assert ta or ua
    assert ia["switch_ons"] >= 0 and 0 <= ia["push_magnitude_N"] <= 800
    # The clamp: no applied torque above the device's limit.
    assert max(abs(t) for r in ra for t in r[3]) <= 30.0 + 1e-9
    # Another seed, another episode.
    rc, *_ = run_recovery_episode(a, device, seed=6)
    assert len(rc) != len(ra) or not np.array_equal(rc[0][0], ra[0][0])


def test_recovery_env_without_a_predictor_is_the_gate_less_device():
    env = envs.Recovery(WALKER, sensors="imu", actuation="sagittal+frontal")
    obs, _ = env.reset(seed=1)
    assert env.action_space.shape == (4,)
    _, _, _, _, info = env.step(np.zeros(4))
    assert info["device_on"]  # gate "always": on from the start


def test_recovery_bad_arguments_raise_value_error():
    with pytest.raises(ValueError, match="not both"):
        envs.Recovery(WALKER, device=DEVICE, predictor=DEVICE)
    with pytest.raises(ValueError, match="elbow"):
        envs.Recovery(WALKER, sensors="elbow")
    with pytest.raises(ValueError, match="/nonexistent/device"):
        envs.Recovery(WALKER, device="/nonexistent/device")
    env = envs.Recovery(WALKER, device=DEVICE)
    with pytest.raises(ValueError, match="before reset"):
        env.step(np.zeros(2))
    env.reset(seed=1)
    with pytest.raises(ValueError, match="expected 2"):
        env.step(np.zeros(3))


def strip_wall_times(x):
    """The JSON without what depends on the machine's speed (wall times)."""
    if isinstance(x, dict):
        return {k: strip_wall_times(v) for k, v in x.items() if "wall" not in k}
    if isinstance(x, list):
        return [strip_wall_times(v) for v in x]
    return x


def test_stability_from_python_is_the_clis_json():
    flags = ["--directions", "4", "--resolution", "400", "--ladder-step", "400", "--max", "2400", "--settle", "1.5"]
    theirs = json.loads(cli("stability", "--policy", WALKER, "--json", *flags).stdout)
    ours = exoguard.stability(policy=WALKER, directions=4, resolution=400, ladder_step=400, max=2400, settle=1.5)
    assert strip_wall_times(ours) == strip_wall_times(theirs)
    assert len(ours["max_survived_N_by_direction"]) == 4 and ours["area_N2"] > 0
    with pytest.raises(ValueError, match="directions"):
        exoguard.stability(policy=WALKER, directions=0)


def test_validate_from_python_is_the_clis_report(tmp_path):
    out = tmp_path / "py"
    ours = exoguard.validate(out=out, policy=WALKER, suites=["gait_cycle"], no_figures=True)
    cli("validate", "--policy", WALKER, "--suite", "gait_cycle", "--no-figures", "--quiet", "--out",
        str(tmp_path / "cli"), expect=ours["exit_status"])
    with open(tmp_path / "cli" / "metrics.json") as f:
        theirs = json.load(f)
    keep = lambda d: strip_wall_times({k: v for k, v in d.items() if k not in ("exit_status", "report")})
    assert keep(ours) == keep(theirs)
    assert ours["exit_status"] in (0, 1) and ours["report"] == str(out / "index.html")
    # A temporary report is removed; bad input is a ValueError with the command line's message.
    assert exoguard.validate(policy=WALKER, suites=["gait_cycle"], no_figures=True)["report"] is None
    with pytest.raises(ValueError, match="stability-directions"):
        exoguard.validate(policy=WALKER, suites=["stability"], stability_directions=0)
