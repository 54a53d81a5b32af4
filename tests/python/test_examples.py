"""The examples/ scripts run as their docstrings say (briefly)."""
import json
import os
import subprocess
import sys

SOURCE = os.environ["EXOGUARD_SOURCE_DIR"]


def test_the_numpy_ppo_example_trains_a_few_iterations():
    script = os.path.join(SOURCE, "examples", "train_walk_ppo_numpy.py")
    r = subprocess.run([sys.executable, script, "--iterations", "2", "--steps", "64", "--json"],
                       capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
    curve = json.loads(r.stdout)
    assert [row["iteration"] for row in curve] == [1, 2]
    assert all(row["episodes"] >= 1 and row["mean_reward_per_step"] > 0 for row in curve)
    bad = subprocess.run([sys.executable, script, "--steps", "1"], capture_output=True, text=True, env=os.environ)
    assert bad.returncode != 0 and "--steps" in bad.stderr


def test_the_push_sweep_example_gives_a_survival_curve():
    script = os.path.join(SOURCE, "examples", "push_sweep.py")
    walker = os.path.join(SOURCE, "trained", "walk")
    r = subprocess.run([sys.executable, script, "--policy", walker, "--magnitudes", "0", "3000", "--phases", "1",
                        "--after", "1"], capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
    curve = json.loads(r.stdout)["curve"]
    assert [c["survived"] for c in curve] == [1, 0]  # unpushed it walks; 3 kN for 40 ms fells it
