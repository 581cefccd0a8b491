"""The experiment runner end to end on a tiny budget, then the plots from its logs."""

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).parents[1]


def test_grid_runs_resumes_and_plots(tmp_path):
    out, logs, figures = tmp_path / "grid", tmp_path / "logs", tmp_path / "figures"
    figures.mkdir()
    command = [
        sys.executable,
        str(ROOT / "benchmarks" / "run_grid.py"),
        "--tasks",
        "sb3_plan/FetchStack1-v0",
        "--variants",
        "planned",
        "plain",
        "--seeds",
        "0",
        "--steps",
        "1100",
        "--eval-freq",
        "1000",
        "--eval-episodes",
        "2",
        "--out",
        str(out),
    ]
    first = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stdout[-2000:] + first.stderr[-2000:]
    trial = out / "sb3_plan_FetchStack1-v0" / "ddpg-planned" / "kappa0" / "seed0"
    done = json.loads((trial / "done.json").read_text())
    assert done["steps"] == 1100 and done["returncode"] == 0
    assert list(trial.rglob("evaluations.npz")) and (trial / "subgoals.csv").exists()
    assert "ObservationNoiseWrapper" in (trial / "config.yml").read_text()

    again = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0
    assert json.loads((trial / "done.json").read_text())["wall_s"] == done["wall_s"]  # not rerun

    plot_command = [sys.executable, str(ROOT / "benchmarks" / "plot_results.py"), "--logs", str(logs)]
    plot = subprocess.run(
        [*plot_command, "--runs", str(out), "--out", str(figures)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert plot.returncode == 0, plot.stderr[-2000:]
    assert (figures / "success_sb3_plan_FetchStack1-v0.png").exists()
    summary = json.loads((figures / "summary.json").read_text())
    assert {row["variant"] for row in summary} == {"planned", "plain"}

    subset = tmp_path / "subset"
    plot = subprocess.run(
        [*plot_command, "--out", str(subset), "--variants", "plain", "--suffix", "plain"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert plot.returncode == 0, plot.stderr[-2000:]
    assert [p.name for p in subset.glob("*.png")] == ["success_sb3_plan_FetchStack1-v0_plain.png"]
    assert {row["variant"] for row in json.loads((subset / "summary.json").read_text())} == {"planned", "plain"}
    noisy = tmp_path / "noisy"
    plot = subprocess.run([*plot_command, "--out", str(noisy), "--kappas", "0.04"], cwd=ROOT, capture_output=True)
    assert plot.returncode == 0 and not list(noisy.glob("*.png"))  # every trial ran at kappa 0


def _grid_command(out: Path, steps: int) -> list[str]:
    return [
        *(sys.executable, str(ROOT / "benchmarks" / "run_grid.py"), "--tasks", "sb3_plan/FetchStack1-v0"),
        *("--seeds", "0", "--steps", str(steps), "--eval-freq", "500", "--eval-episodes", "1"),
        *("--checkpoint-freq", "1000", "--num-cpus", "1", "--out", str(out)),
    ]


def _kill_everything_under(session: subprocess.Popen, marker: str) -> None:
    """What the end of a session does to a running grid: its driver, Ray and the training die."""
    os.killpg(session.pid, signal.SIGKILL)
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            if marker.encode() in cmdline.read_bytes():
                os.kill(int(cmdline.parent.name), signal.SIGKILL)
        except (OSError, ValueError):
            pass  # gone already
    session.wait(timeout=60)


def test_killed_trial_resumes_from_its_checkpoint_and_a_finished_one_extends(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from trial_logs import merged_evaluations

    out = tmp_path / "grid"
    trial = out / "sb3_plan_FetchStack1-v0" / "ddpg-planned" / "kappa0" / "seed0"
    checkpoint = trial / "checkpoints" / "rl_model_vecnormalize_1000_steps.pkl"
    session = subprocess.Popen(
        _grid_command(out, 5000), cwd=ROOT, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    deadline = time.time() + 300
    while not checkpoint.exists() and session.poll() is None and time.time() < deadline:
        time.sleep(0.2)
    assert checkpoint.exists(), "the trial wrote no checkpoint at step 1000"
    time.sleep(1)  # let the pickle be closed
    _kill_everything_under(session, str(tmp_path))
    assert not (trial / "done.json").exists()

    resumed = subprocess.run(_grid_command(out, 1500), cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert resumed.returncode == 0, resumed.stdout[-2000:] + resumed.stderr[-2000:]
    done = json.loads((trial / "done.json").read_text())
    assert done["segments"] == [0, 1000] and done["steps"] == 1500
    assert "Loading replay buffer" in (trial / "from1000" / "train.log").read_text()
    assert merged_evaluations(trial)["timesteps"].tolist() == [500, 1000, 1500]

    extended = subprocess.run(_grid_command(out, 2000), cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert extended.returncode == 0, extended.stdout[-2000:] + extended.stderr[-2000:]
    assert json.loads((trial / "done.json").read_text())["segments"] == [0, 1000, 1500]
    assert merged_evaluations(trial)["timesteps"].tolist() == [500, 1000, 1500, 2000]
    assert len(list(trial.rglob("replay_buffer.pkl"))) == 1  # only the final save keeps its buffer
    assert not list(trial.rglob("checkpoints/*replay_buffer*"))
    assert (trial / "checkpoints" / "rl_model_1000_steps.zip").exists()  # kept, to evaluate again
    from trace_episode import checkpoint_files

    model, stats = checkpoint_files(trial, "final")  # the furthest save, in the last segment
    assert model.is_relative_to(trial / "from1500") and model.exists() and stats.exists()
    assert checkpoint_files(trial, "1500")[0].is_relative_to(trial / "from1000")
    with pytest.raises(SystemExit, match="no save at step 999; its saves: 1000, 1500, 2000"):
        checkpoint_files(trial, "999")
    from actor_drift import actor_weights, relative_distance

    first, last = actor_weights(trial, "1000"), actor_weights(trial, "final")  # saves of two segments
    assert first.ndim == 1 and first.shape == last.shape == actor_weights(trial, "1000", "actor_target.").shape
    assert relative_distance(first, first) == 0 and relative_distance(2 * first, first) == pytest.approx(1.0)
    with pytest.raises(SystemExit, match="has no critic_target.x"):
        actor_weights(trial, "1000", "critic_target.x")

    # A new variant fine-tunes the finished trial's agent: its model and statistics, not its buffer.
    init_from = ["--init-from", str(trial.parent / "seed{seed}")]
    refused = subprocess.run(_grid_command(out, 600) + init_from, cwd=ROOT, capture_output=True, text=True)
    assert refused.returncode == 2 and "--init-from needs --tag" in refused.stderr
    tuned = subprocess.run(
        _grid_command(out, 600) + init_from + ["--tag", "tuned"], cwd=ROOT, capture_output=True, text=True, timeout=600
    )
    assert tuned.returncode == 0, tuned.stdout[-2000:] + tuned.stderr[-2000:]
    tuned_trial = trial.parents[2] / "ddpg-planned+tuned" / "kappa0" / "seed0"
    done = json.loads((tuned_trial / "done.json").read_text())
    assert done["init_from"] == str(trial.resolve()) and done["init_from_step"] == 2000 and done["segments"] == [0]
    assert done["env_steps_total"] == 2000 + 600  # the source's steps count in the budget
    log = (tuned_trial / "train.log").read_text()
    assert "Loading pretrained agent" in log and "Loading replay buffer" not in log
    extended = subprocess.run(
        _grid_command(out, 700) + ["--tag", "tuned"], cwd=ROOT, capture_output=True, text=True, timeout=600
    )
    assert extended.returncode == 0, extended.stdout[-2000:] + extended.stderr[-2000:]
    done = json.loads((tuned_trial / "done.json").read_text())  # resumed from its own save, source kept
    assert done["init_from_step"] == 2000 and done["segments"] == [0, 600] and done["env_steps_total"] == 2700
    assert "Loading replay buffer" in (tuned_trial / "from600" / "train.log").read_text()

    # A two-block task starts from another count's agent only by the object-centric weights (--entities).
    two_blocks = [part.replace("FetchStack1", "FetchStack2") for part in _grid_command(out, 600)]
    refused = subprocess.run(two_blocks + ["--entities", "fetch_blocks"], cwd=ROOT, capture_output=True, text=True)
    assert refused.returncode == 2 and "--entities needs --init-from or --curriculum" in refused.stderr


def test_trial_config_overrides_wrapper_kwargs_and_hyperparams_and_refuses_them_without_a_planner(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from run_grid import parse_key_values, trial_config, variant_label, with_mixture_noise

    parsed = parse_key_values(["learning_rate=1e-4", "gamma=0.98", "lr=lin_0.001", "policy_kwargs=dict(a=1)"])
    assert parsed == {"learning_rate": 1e-4, "gamma": 0.98, "lr": "lin_0.001", "policy_kwargs": "dict(a=1)"}
    config = trial_config("FetchPickAndPlace-v4", "ddpg", "planned", 0.04, tmp_path, 0, {"replan_patience": 3})
    wrappers = config["FetchPickAndPlace-v4"]["env_wrapper"]
    assert wrappers[0]["sb3_plan.wrappers.ObservationNoiseWrapper"]["kappa"] == 0.04
    assert wrappers[1]["sb3_plan.wrappers.PlannerSubgoalWrapper"]["replan_patience"] == 3
    assert variant_label("planned", {"replan_patience": 3}) == "planned+replan_patience=3"
    assert variant_label("planned", {}, "v2") == "planned+v2"
    config = trial_config("FetchPickAndPlace-v4", "ddpg", "planned", 0.0, tmp_path, 0, {}, {"batch_size": 64})
    assert config["FetchPickAndPlace-v4"]["batch_size"] == 64
    shared = "sb3_plan.goal_normalization.SharedGoalStatistics"
    extra = parse_key_values([f"callback=[{shared}]"], "--hyperparams")
    callbacks = trial_config("FetchPickAndPlace-v4", "ddpg", "planned", 0.0, tmp_path, 1000, {}, extra)[
        "FetchPickAndPlace-v4"
    ]["callback"]
    names = [next(iter(c)) if isinstance(c, dict) else c for c in callbacks]
    assert names == ["sb3_plan.callbacks.SubgoalMetricsCallback", "sb3_plan.callbacks.PrunedCheckpointCallback", shared]
    mix = "sb3_plan/FetchStackMix2-v0"
    noisy = trial_config(mix, "ddpg", "entities", 0.04, tmp_path, 0)[mix]
    assert noisy["env_kwargs"]["kappa"] == 0.04  # a mixture plans inside its env: the noise is its argument
    assert "kappa" not in trial_config(mix, "ddpg", "entities", 0.0, tmp_path, 0)[mix]["env_kwargs"]
    assert with_mixture_noise(noisy, {}, {}) == ({}, {"kappa": 0.04})  # the entry's env_kwargs train
    assert with_mixture_noise(noisy, {"counts": [2]}, {}) == ({"counts": [2], "kappa": 0.04}, {})  # evaluated on them
    assert with_mixture_noise(noisy, {}, {"counts": [2]}) == ({}, {"counts": [2], "kappa": 0.04})
    assert with_mixture_noise(noisy, {"a": 1}, {"b": 2}) == ({"a": 1, "kappa": 0.04}, {"b": 2, "kappa": 0.04})
    sac = trial_config("sb3_plan/PointFourRooms-v0", "sac", "planned", 0.0, tmp_path, 0)["sb3_plan/PointFourRooms-v0"]
    assert sac["callback"] == [  # the entry's own callbacks kept, its metrics logged to the trial's file
        {"sb3_plan.callbacks.SubgoalMetricsCallback": {"log_path": str(tmp_path / "subgoals.csv")}},
        {"sb3_plan.callbacks.AveragedActorCallback": {"horizon": 10000}},
    ]
    with pytest.raises(ValueError, match="no PlannerSubgoalWrapper"):
        trial_config("FetchPickAndPlace-v4", "ddpg", "plain", 0.0, tmp_path, 0, {"replan_patience": 3})


def test_bands_span_seeds_whose_episodes_end_at_different_steps_and_the_table_reports_plan_progress():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from plot_results import FINAL_EPISODES, band, markdown_table, summarise

    # seed 0 logs step / 10 at steps 0, 10, 20; seed 1 logs 1 + step / 10 at steps 5, 15, 25
    grid, median, low, high = band([([0, 10, 20], [0.0, 1.0, 2.0]), ([5, 15, 25], [1.5, 2.5, 3.5])])
    assert grid.tolist() == [5, 10, 15, 20]  # the steps logged, within the range both cover
    assert median == pytest.approx([1.0, 1.5, 2.0, 2.5])  # halfway between the two: 0.5 + step / 10
    assert (low < median).all() and (median < high).all()
    # curves on one grid are not interpolated between their points: no median where no seed was
    _, median, _, _ = band([([5, 10], [1.0, 0.0]), ([5, 10], [0.0, 0.0]), ([5, 10], [0.0, 1.0])])
    assert median.tolist() == [0.0, 0.0]

    def trial(seed, progress):
        meta = {"task": "t", "algo": "ddpg", "variant": "planned", "kappa": 0.0, "steps": 100, "seed": seed}
        return meta | {"wall_s": 60.0, "eval_steps": [100], "eval_success": [0.0], "train_progress": progress}

    early = [5.0] * 10  # outside the final window: must not count
    rows = summarise([trial(0, early + [1.0] * FINAL_EPISODES), trial(1, early + [2.0] * FINAL_EPISODES)])
    assert rows[0]["final_progress_median"] == 1.5
    assert markdown_table(rows).splitlines()[-1].endswith("| -, - | 1.50 | -, - | 0.00, 0.00 |")


def test_held_counts_the_evaluations_below_70_after_the_first_90_and_the_last_five_are_averaged():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from plot_results import dips_after_reaching, summarise

    success = [0.0, 0.5, 0.9, 0.6, 1.0, 0.65, 0.95, 0.7]
    meta = {"task": "t", "algo": "ddpg", "variant": "planned", "kappa": 0.0, "steps": 80, "seed": 0, "wall_s": 1.0}
    trial = meta | {"eval_steps": list(range(10, 90, 10)), "eval_success": success}
    assert dips_after_reaching(trial) == [2, 5]  # 0.6 and 0.65 of the five after 0.9; 0.7 is not below
    assert dips_after_reaching(trial | {"eval_success": [0.0, 0.8] + [0.0] * 6}) is None
    row = summarise([trial])[0]
    assert row["below_70_after_90_per_seed"] == [[2, 5]]
    assert row["last_5_mean_per_seed"] == [pytest.approx(0.78)]


def test_curriculum_carries_each_stage_to_the_next_and_counts_every_stage(tmp_path):
    out = tmp_path / "grid"
    extractor = "__import__('sb3_plan.extractors', fromlist=['x']).EntityExtractor"
    policy_kwargs = (
        f"dict(net_arch=[16], features_extractor_class={extractor}, features_extractor_kwargs=dict(embed_dim=8))"
    )
    command = [
        *(sys.executable, str(ROOT / "benchmarks" / "run_grid.py"), "--curriculum", "--entities", "fetch_blocks"),
        *("--tasks", "sb3_plan/FetchStack1-v0", "sb3_plan/FetchStack2-v0", "--steps", "1100", "1200"),
        *("--eval-freq", "1000", "--eval-episodes", "1", "--out", str(out), "--tag", "entities"),
        *("--hyperparams", f"policy_kwargs={policy_kwargs}", "learning_starts=100", "gradient_steps=1"),
    ]  # fmt: skip
    run = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    first, second = (out / f"sb3_plan_FetchStack{n}-v0" / "ddpg-planned+entities" / "kappa0" / "seed0" for n in (1, 2))
    stage_one = (first / "config.yml").read_text()
    assert "StopOnSuccessCallback" in stage_one and "CarryAgentCallback" not in stage_one
    stage_two = (second / "config.yml").read_text()
    assert "CarryAgentCallback" in stage_two and "StopOnSuccessCallback" not in stage_two  # the last stage runs on
    assert "CarryAgentCallback: started from" in (second / "train.log").read_text()
    done = json.loads((second / "done.json").read_text())
    assert done["init_from"] == str(first) and done["entities"] == "fetch_blocks"
    assert done["env_steps_total"] == 1100 + 1200
    record = json.loads((second / "trial.json").read_text())  # what the trial runs, written once per run
    assert (record["task"], record["steps"], record["entities"], record["init_from"]) == (
        "sb3_plan/FetchStack2-v0",
        1200,
        "fetch_blocks",
        str(first),
    )
    rerun = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert rerun.returncode == 0 and json.loads((second / "done.json").read_text()) == done  # finished: skipped
    zero_shot = [sys.executable, "trace_episode.py", "--trial", str(first), "--task", "sb3_plan/FetchStack3-v0"]
    traced = subprocess.run(zero_shot + ["--carry", "fetch_blocks", "--episodes", "1", "--summary"],
                            cwd=ROOT / "benchmarks", capture_output=True, text=True, timeout=300)  # fmt: skip
    assert traced.returncode == 0 and "sb3_plan/FetchStack3-v0: success" in traced.stdout, traced.stderr[-2000:]
    lifted = ["--wrapper-kwargs", "domain_kwargs={lift: 0.1}", "settle_steps=2", "--progress-skipping", "lift_from_"]
    traced = subprocess.run(zero_shot + ["--carry", "fetch_blocks", "--episodes", "1", "--summary", *lifted],
                            cwd=ROOT / "benchmarks", capture_output=True, text=True, timeout=300)  # fmt: skip
    assert traced.returncode == 0, traced.stderr[-2000:]
    assert "plan progress without the lift_from_ actions: mean" in traced.stdout
    traced = subprocess.run(zero_shot + ["--carry", "fetch_blocks", "--episodes", "1", "--atoms", *lifted],
                            cwd=ROOT / "benchmarks", capture_output=True, text=True, timeout=300)  # fmt: skip
    assert traced.returncode == 0, traced.stderr[-2000:]
    first = next(line for line in traced.stdout.splitlines() if line.startswith("  0 S: "))
    assert "(rests o1)" in first and "| action: move_gripper_to_o" in first and "| G_sub: [" in first


def test_env_kwargs_reach_the_env_and_eval_env_kwargs_the_evaluations(tmp_path):
    import yaml

    command = [
        *(sys.executable, str(ROOT / "benchmarks" / "run_grid.py"), "--tasks", "sb3_plan/PointFourRooms-v0"),
        *("--seeds", "0", "--steps", "1100", "--eval-freq", "1000", "--eval-episodes", "1", "--num-cpus", "1"),
        *("--checkpoint-freq", "0", "--out", str(tmp_path), "--env-kwargs", "continuing_task=false"),
    ]
    untagged = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert untagged.returncode == 2 and "--env-kwargs needs --tag" in untagged.stderr
    tagged = [*command, "--eval-env-kwargs", "continuing_task=true", "--tag", "episodic"]
    ran = subprocess.run(tagged, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert ran.returncode == 0, ran.stdout[-2000:] + ran.stderr[-2000:]
    trial = tmp_path / "sb3_plan_PointFourRooms-v0" / "ddpg-planned+episodic" / "kappa0" / "seed0"
    written = json.loads((trial / "trial.json").read_text())
    assert written["env_kwargs"] == {"continuing_task": False}
    assert written["eval_env_kwargs"] == {"continuing_task": True}
    log = (trial / "train.log").read_text()
    assert "env_kwargs={'continuing_task': False}" in log and "eval_env_kwargs={'continuing_task': True}" in log
    config = yaml.safe_load((trial / "config.yml").read_text())["sb3_plan/PointFourRooms-v0"]
    assert config["env_kwargs"] == {"continuing_task": False}  # the file says what the segment trained on
    probe = [sys.executable, "critic_probe.py", "--trial", str(trial), "--episodes", "1", "--every", "50"]
    probed = subprocess.run([*probe, "--levels", "3", "--out", str(tmp_path / "probe.json")], cwd=ROOT / "benchmarks",
                            capture_output=True, text=True, timeout=300)  # fmt: skip
    assert probed.returncode == 0, probed.stderr[-2000:]
    result = json.loads((tmp_path / "probe.json").read_text())
    assert result["states"] > 0 and result["episodes"] == 1
    assert 0 <= result["controller_beats_median"] <= 1 and result["action_gap_median"] >= 0
    summary = subprocess.run([*probe[:2], "--summary", *[str(tmp_path / "probe.json")] * 3], cwd=ROOT / "benchmarks",
                             capture_output=True, text=True, timeout=120)  # fmt: skip
    assert summary.returncode == 0 and summary.stdout.count("controller beats") == 3, summary.stderr[-2000:]
    scripted = "{sb3_plan.wrappers.ScriptedStartWrapper: {controller: point_mass, max_steps: 5, prob: 1}}"
    trace = [sys.executable, "trace_episode.py", "--trial", str(trial), "--episodes", "2", "--summary"]
    traced = subprocess.run([*trace, "--add-wrapper", scripted], cwd=ROOT / "benchmarks", capture_output=True,
                            text=True, timeout=300)  # fmt: skip
    assert traced.returncode == 0, traced.stderr[-2000:]
    assert re.search(r"2 episodes started along a scripted run; by the plan progress they started at 0, 1, \.\.\.: "
                     r"\[.*\]; \d of them went further; successes by the progress they started at: \[[\d, ]*\]",
                     traced.stdout), traced.stdout  # fmt: skip
    still = subprocess.run([*trace, "--zero-actions", "--final-gap"], cwd=ROOT / "benchmarks", capture_output=True,
                           text=True, timeout=300)  # fmt: skip
    assert still.returncode == 0, still.stderr[-2000:]
    assert "success 0% over 2 episodes" in still.stdout and "plan progress 0, 1, ...: [2]" in still.stdout, still.stdout
    assert "0 episodes ended with the plan done, 0 of them the env's success; where it was missed (0)" in still.stdout
    split = subprocess.run([*trace, "--zero-actions", "--split", "torso", "0", "100"], cwd=ROOT / "benchmarks",
                           capture_output=True, text=True, timeout=300)  # fmt: skip
    assert split.returncode == 0, split.stderr[-2000:]
    assert "torso starting below 100 on axis 0: 2 episodes, success 0%; by plan progress 0, 1, ...: [2]" in split.stdout
    assert "torso starting at or above 100 on axis 0: 0 episodes" in split.stdout, split.stdout
    unknown = subprocess.run([*trace, "--split", "rake", "0", "1"], cwd=ROOT / "benchmarks", capture_output=True,
                             text=True, timeout=300)  # fmt: skip
    assert unknown.returncode == 2 and "--split rake 0 1" in unknown.stderr and "torso" in unknown.stderr


def test_trace_episode_acts_with_the_target_actor_and_refuses_a_learner_without_one():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import torch
    from stable_baselines3 import DDPG, SAC
    from trace_episode import act_with_target_actor

    model = DDPG("MlpPolicy", "Pendulum-v1", policy_kwargs={"net_arch": [8]})
    with torch.no_grad():
        for weight in model.actor_target.parameters():
            weight.add_(1.0)  # the target actor apart from the actor
    act_with_target_actor(model)
    target = dict(model.actor_target.named_parameters())
    assert all(torch.equal(weight, target[name]) for name, weight in model.actor.named_parameters())
    with pytest.raises(ValueError, match="needs a learner with a target actor .DDPG, TD3.; SAC has none"):
        act_with_target_actor(SAC("MlpPolicy", "Pendulum-v1", policy_kwargs={"net_arch": [8]}))


def test_rake_probe_counts_the_pulls_legs_as_rake_steps_and_lists_them_farthest_first_before_the_pull():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import RAKE_ACTIONS, moves_rake, table_steps

    from sb3_plan.domains import tool_use

    legs = [tool_use.leg_action(r) for r in tool_use.pull_radii(0.12)]  # 36, 24 and 12 cm
    assert all(moves_rake(step) for step in [*RAKE_ACTIONS, *legs])
    assert not any(moves_rake(step) for step in ("grasp_rake", "move_gripper_to_rake", None))
    rows = table_steps({legs[2], legs[0], "grasp_rake", legs[1]}, first=("move_gripper_to_rake",))
    assert rows == ["move_gripper_to_rake", *RAKE_ACTIONS[:2], *legs, RAKE_ACTIONS[2]]
    assert table_steps(set()) == list(RAKE_ACTIONS)


def test_rake_probe_counts_the_transitions_that_moved_the_rake_and_those_with_closed_fingers(tmp_path):
    import pickle
    from types import SimpleNamespace

    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import buffer_moves

    before = np.zeros((4, 1, 28))
    before[:, 0, 12:14] = [[0.05, 0.05], [0.05, 0.05], [0.016, 0.016], [0.016, 0.016]]  # open, open, closed, closed
    after = before.copy()
    after[[1, 2], 0, 3] += 0.02  # the rake tip moves 2 cm in x: once open, once closed
    buffer = SimpleNamespace(buffer_size=10, full=False, pos=4, observations={"observation": before},
                             next_observations={"observation": after})  # fmt: skip
    path = tmp_path / "buffer.pkl"
    path.write_bytes(pickle.dumps(buffer))
    found = buffer_moves(path)
    assert "4 transitions; the rake moved > 5 mm in 50.0%, > 1 cm in 50.0%" in found
    assert "the fingers closed (< 4.5 cm) in 50.0%; the rake moved > 5 mm with them closed in 25.0%" in found
    assert "closed 2.0 steps in a row on average, and 0.0% of the closed steps in runs of 20 or more" in found
    achieved = np.zeros((4, 1, 9))
    achieved[:, 0, 3:6] = before[:, 0, 3:6]
    moved_to = achieved.copy()
    moved_to[:, 0, 3:6] = after[:, 0, 3:6]
    desired = np.zeros((4, 1, 9))
    desired[2, 0, 3] = -0.2  # the closed move's subgoal lies 20 cm back: it went away from it
    buffer.observations.update(achieved_goal=achieved, desired_goal=desired)
    buffer.next_observations["achieved_goal"] = moved_to
    path.write_bytes(pickle.dumps(buffer))
    assert "of the 1 of those moves whose subgoal's rake lay more than 8 cm away, 0.0% went toward it, 100.0% away" in (
        buffer_moves(path)
    )


def test_closed_runs_are_the_lengths_of_consecutive_closed_steps():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import closed_runs

    np.testing.assert_array_equal(closed_runs(np.array([1, 1, 0, 1, 0, 0, 1, 1, 1], bool)), [2, 1, 3])
    assert closed_runs(np.zeros(3, bool)).size == 0


def test_curriculum_frontier_counts_each_segments_steps_from_its_start(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from curriculum_frontier import frontier_moves

    def table(steps_left, timesteps):
        rows = [
            "| curriculum/ |  |",
            f"|    steps_left | {steps_left} |",
            "| time/ |  |",
            f"|    total_timesteps | {timesteps} |",
        ]
        return "\n".join(rows) + "\n"

    (tmp_path / "train.log").write_text(table(1, 500) + table(1, 1500) + table(2, 2500))
    (tmp_path / "from10000").mkdir()
    (tmp_path / "from10000" / "train.log").write_text(table(2, 400) + table(3, 1400))
    assert frontier_moves(tmp_path) == [(1, 500), (2, 2500), (2, 10400), (3, 11400)]


def test_spearman_ranks_give_ties_their_mean_rank():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from critic_probe import ranks

    np.testing.assert_array_equal(ranks([0.5, 0.1, 0.5, 0.9]), [2.5, 1, 2.5, 4])


def test_an_unfinished_fine_tuned_trial_counts_its_sources_steps(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from plot_results import _unfinished_meta

    trial = tmp_path / "seed0"
    trial.mkdir()
    record = {"task": "sb3_plan/FetchStack2-v0", "algo": "ddpg", "variant": "planned", "kappa": 0.0, "seed": 0,
              "wrapper_kwargs": {}, "tag": "from1", "steps": 700}  # fmt: skip
    (trial / "trial.json").write_text(json.dumps(record))
    (trial / "init_from.json").write_text(json.dumps({"init_from_step": 2000, "init_from_env_steps": 2000}))
    for name in ("config.yml", "train.log"):
        (trial / name).write_text("")
    meta = _unfinished_meta(trial, 500)
    assert (meta["variant"], meta["steps"], meta["env_steps_total"]) == ("planned+from1", 500, 2500)
    assert meta["budget"] == 700


def test_an_arms_unfinished_seeds_are_one_row_and_one_curve_wherever_they_stopped():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from plot_results import label, summarise

    def trial(seed, steps, budget=None):
        meta = {"task": "t", "algo": "ddpg", "variant": "planned", "kappa": 0.0, "steps": steps, "seed": seed}
        meta |= {"wall_s": 1.0, "eval_steps": [steps], "eval_success": [0.5], "stopped_early": budget is not None}
        return meta | ({"budget": budget} if budget else {})

    arm = [trial(0, 550, budget=700), trial(1, 555, budget=700), trial(2, 700)]  # seed 2 finished
    rows = summarise(arm)
    assert len(rows) == 1 and rows[0]["seed_ids"] == [0, 1, 2] and rows[0]["env_steps"] == 700
    assert len({label(t) for t in arm}) == 1
    assert len(summarise(arm + [trial(0, 300)])) == 2  # a finished run to another budget stays apart


def test_a_trial_started_from_an_unfinished_fine_tuned_trial_counts_both_sources(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from trial_logs import env_steps_at

    (tmp_path / "init_from.json").write_text(json.dumps({"init_from_step": 300000, "init_from_env_steps": 300000}))
    assert env_steps_at(tmp_path, 350000) == 650000  # 350k here, 300k in the trial it started from
    assert env_steps_at(tmp_path / "from_scratch", 350000) == 350000


def test_a_fork_continues_the_sources_save_with_its_buffer_under_its_own_config(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import yaml
    from run_grid import fork
    from trial_logs import latest_checkpoint, wall_seconds

    source, folder = tmp_path / "source", tmp_path / "fork"
    (source / "from1000" / "checkpoints").mkdir(parents=True)
    for name in (
        "rl_model_500_steps.zip",
        "rl_model_replay_buffer_500_steps.pkl",
        "rl_model_vecnormalize_500_steps.pkl",
    ):
        (source / "from1000" / "checkpoints" / name).write_text(name)
    entry = {"sb3_plan/FetchStack2-v0": {"normalize": "{'norm_obs': True}", "gamma": 0.98}}
    (source / "from1000" / "config.yml").write_text(yaml.safe_dump(entry))
    (source / "init_from.json").write_text(json.dumps({"init_from_env_steps": 300000}))
    assert "no complete save at 2000" in fork(source, 2000, folder, entry) and not folder.exists()
    changed = {"sb3_plan/FetchStack2-v0": {**entry["sb3_plan/FetchStack2-v0"], "gamma": 0.95}}
    assert fork(source, 1500, folder, changed) == ""
    save = latest_checkpoint(folder)  # the trial resumes from it: step, buffer and statistics
    assert save.step == 1500 and save.replay_buffer.read_text() == "rl_model_replay_buffer_500_steps.pkl"
    assert yaml.safe_load((folder / "config.yml").read_text()) == changed
    record = json.loads((folder / "init_from.json").read_text())
    assert record == {"init_from_env_steps": 300000, "forked_from": str(source), "forked_at": 1500}
    assert wall_seconds(folder) == 0  # its top folder holds the save, no training of its own


def test_a_fork_at_a_finished_segments_end_takes_its_final_save_not_the_pruned_checkpoint(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import yaml
    from run_grid import fork
    from trial_logs import latest_checkpoint

    source, folder = tmp_path / "source", tmp_path / "fork"
    segment = source / "from1000"
    (segment / "checkpoints").mkdir(parents=True)
    for name in ("rl_model_500_steps.zip", "rl_model_vecnormalize_500_steps.pkl"):  # its buffer pruned at the end
        (segment / "checkpoints" / name).write_text(name)
    run = segment / "logs" / "ddpg" / "sb3_plan-FetchStack2-v0_1"
    (run / "sb3_plan-FetchStack2-v0").mkdir(parents=True)
    for path in (
        run / "sb3_plan-FetchStack2-v0.zip",
        run / "replay_buffer.pkl",
        run / "sb3_plan-FetchStack2-v0" / "vecnormalize.pkl",
    ):
        path.write_text(path.name)
    (segment / "segment.yml").write_text(yaml.safe_dump({"start": 1000, "steps": 500}))
    entry = {"sb3_plan/FetchStack2-v0": {"normalize": "{'norm_obs': True}"}}
    (segment / "config.yml").write_text(yaml.safe_dump(entry))
    assert fork(source, 1500, folder, entry) == ""
    save = latest_checkpoint(folder)
    assert save.step == 1500 and save.replay_buffer.read_text() == "replay_buffer.pkl"
    assert save.model.read_text() == "sb3_plan-FetchStack2-v0.zip"


def test_a_kept_agent_is_a_save_without_its_buffer_that_a_trial_can_start_from(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import yaml
    from keep_agents import keep, main
    from trial_logs import env_steps_at, latest_checkpoint

    trial, dest = tmp_path / "trial", tmp_path / "kept"
    entry = {"sb3_plan/FetchStack2-v0": {"normalize": "{'norm_obs': True}"}}
    for segment, names in ((trial, ("500",)), (trial / "from1000", ("500", "1000"))):
        (segment / "checkpoints").mkdir(parents=True)
        (segment / "config.yml").write_text(yaml.safe_dump(entry))
        for n in names:
            for kind in ("", "vecnormalize_", "replay_buffer_"):
                suffix = ".zip" if not kind else ".pkl"
                (segment / "checkpoints" / f"rl_model_{kind}{n}_steps{suffix}").write_text(f"{segment.name} {kind}{n}")
    (trial / "from1000" / "checkpoints" / "rl_model_replay_buffer_1000_steps.pkl").unlink()  # a finished trial's
    (trial / "init_from.json").write_text(json.dumps({"init_from_env_steps": 300000}))
    assert latest_checkpoint(trial).step == 1500  # resuming needs the buffer; starting from it does not
    assert keep(trial, dest) == 2000
    save = latest_checkpoint(dest, replay_buffer=False)
    assert save.step == 2000 and save.model.read_text() == "from1000 1000" and not save.replay_buffer.exists()
    assert save.vecnormalize.read_text() == "from1000 vecnormalize_1000"
    assert latest_checkpoint(dest) is None  # nothing to resume: a trial starts from it with an empty buffer
    assert env_steps_at(dest, 2000) == 302000  # the stages before it still count
    assert json.loads((dest / "kept_from.json").read_text())["env_steps"] == 302000
    with pytest.raises(SystemExit, match="has no save"):
        main(["--trial", str(tmp_path / "kept" / "checkpoints"), "--out", str(tmp_path / "again")])
    assert keep(trial, tmp_path / "earlier", step=1500) == 1500  # an earlier save, on request
    assert latest_checkpoint(tmp_path / "earlier", replay_buffer=False).model.read_text() == "from1000 500"
    with pytest.raises(FileNotFoundError, match=r"at step 1200 \(its saves: \[500, 1500, 2000\]\)"):
        keep(trial, tmp_path / "none", step=1200)


def test_progress_by_count_tells_a_mixture_episodes_count_from_its_length():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from progress_by_count import by_count

    rows = [  # a two-block episode, a one-block one, then two-block ones in the next window
        {"timesteps": "100", "plan_progress": "2", "success": "0"},
        {"timesteps": "150", "plan_progress": "3", "success": "1"},
        {"timesteps": "250", "plan_progress": "5", "success": "1"},
        {"timesteps": "350", "plan_progress": "1", "success": "0"},
    ]
    expected = {0: {1: (3.0, 1.0, 1), 2: (2.0, 0.0, 1)}, 200: {2: (3.0, 0.5, 2)}}
    assert by_count(rows, window=200, steps_per_object=50) == expected


def test_progress_by_count_averages_each_windows_evaluations(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from progress_by_count import evaluations_by_window

    logs = tmp_path / "logs" / "ddpg" / "task_1"
    logs.mkdir(parents=True)
    successes = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)  # 0 %, 50 %, 100 %, 50 %
    np.savez(logs / "evaluations.npz", timesteps=np.array([100, 200, 300, 400]), successes=successes)
    assert evaluations_by_window(tmp_path, window=200) == {0: 0.25, 200: 0.75}  # steps in (0, 200], (200, 400]
    assert evaluations_by_window(tmp_path / "none", window=200) == {}


def test_grasp_probe_finds_the_steps_at_the_block_and_the_scripted_grasp_closes_there():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import gymnasium as gym
    from grasp_probe import probe
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from sb3_plan.controllers import fetch_blocks
    from sb3_plan.slots import OBS_KEYS

    venv = VecNormalize(
        DummyVecEnv([lambda: gym.make("sb3_plan/FetchStackMix2-v0", counts=[2])]), norm_obs_keys=OBS_KEYS
    )
    venv.training = False

    class Scripted:  # acts on the raw observation, so masking the other block changes nothing
        def predict(self, obs, deterministic=True):
            raw = {key: value[0] for key, value in venv.get_original_obs().items()}
            return fetch_blocks(raw)[None], None

    fingers, heading = probe(Scripted(), venv, episodes=1)
    kinds = {kind for kind, _ in fingers}
    assert kinds == {"on another block, 1 other block(s)", "to its target, 1 other block(s)"}
    for values in fingers.values():
        seen, alone = np.array(values).T
        assert np.array_equal(seen, alone) and (seen < 0).mean() > 0.5  # it closes on the block it moves
    assert {kind for kind, _ in heading} == kinds  # it carries each block
    assert all(-1 <= seen <= 1 and seen == alone for values in heading.values() for seen, alone in values)


def test_release_probe_records_the_scripted_controllers_towers_and_they_stand():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import gymnasium as gym
    from release_probe import releases
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from sb3_plan.controllers import fetch_blocks
    from sb3_plan.slots import OBS_KEYS

    venv = VecNormalize(
        DummyVecEnv([lambda: gym.make("sb3_plan/FetchStackMix2-v0", counts=[2])]), norm_obs_keys=OBS_KEYS
    )
    venv.training = False

    class Scripted:
        def predict(self, obs, deterministic=True):
            return fetch_blocks({key: value[0] for key, value in venv.get_original_obs().items()})[None], None

    found = releases(Scripted(), venv, episodes=2)
    assert len(found) == 2
    for record in found:
        assert record["offset"] < 0.025 and 0.04 < record["height"] < 0.08  # on the lower block, within the threshold
        assert not record["fell"] and isinstance(record["opens"], bool) and record["speed"] >= 0


def test_stall_probe_counts_the_scripted_successes_and_where_a_still_agent_stalls():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize
    from stall_probe import goal_atoms_lost, stalls

    from sb3_plan.controllers import fetch_blocks
    from sb3_plan.slots import OBS_KEYS
    from sb3_plan.wrappers import SubgoalObjectMask

    make = lambda: SubgoalObjectMask(gym.make("sb3_plan/FetchStackMix2-v0", counts=[2]))  # noqa: E731
    venv = VecNormalize(DummyVecEnv([make]), norm_obs_keys=OBS_KEYS)
    venv.training = False

    class Scripted:
        def predict(self, obs, deterministic=True):
            return fetch_blocks({key: value[0] for key, value in venv.get_original_obs().items()})[None], None

    class Still:
        def predict(self, obs, deterministic=True):
            return np.zeros((1, 4), dtype=np.float32), None

    assert stalls(Scripted(), venv, episodes=2) == ([], 2)
    found, successes = stalls(Still(), venv, episodes=1)
    assert successes == 0 and len(found) == 1
    (row,) = found
    assert (
        row["step"].startswith("move_gripper_to_o") and row["steps_in_it"] == 100 and row["last_steps"] == [row["step"]]
    )
    assert not row["slots_reached"] and f"(gripper_at {row['step'][-2:]})" in row["missing"]
    assert row["blocks_moved"] < 1e-6 and sum(row["mask"]) == 1  # it sees the block the gripper is sent to
    assert row["goal_best"] == row["goal_end"] and row["goal_lost"] == [] and row["lost_under"] is None
    built, knocked = frozenset({"(at_target o2)", "(on o1 o2)"}), frozenset({"(at_target o2)"})
    assert goal_atoms_lost([frozenset(), knocked, built, built, knocked]) == (2, 1, ["(on o1 o2)"], 4)
    assert goal_atoms_lost([frozenset(), knocked, built]) == (2, 2, [], None)

    planner = __import__("trace_episode").active_planner(venv)  # (on o1 o2) is read where o2 is, not its slot
    o2 = np.array([1.3, 0.75, 0.425])
    desired = np.concatenate([o2 + [0, -0.02, 0.07], o2 + [0, -0.02, 0.05], o2 + [0, -0.02, 0]])
    achieved = np.concatenate([o2 + [0, -0.025, 0.07], o2 + [0, -0.025, 0.05], o2])
    assert planner.layout.reached(achieved, desired, None)
    assert planner.domain.abstraction.atoms_missing(achieved, desired) == ["(on o1 o2)"]


def test_trace_refuses_wrapper_kwargs_that_no_planner_wrapper_would_take(tmp_path):
    import yaml

    from sb3_plan import zoo

    task = "sb3_plan/FetchStackMix2-v0"  # a mixture plans inside its env: no PlannerSubgoalWrapper entry
    (tmp_path / "config.yml").write_text(yaml.safe_dump({task: zoo.hyperparams("ddpg")[task]}))
    command = [sys.executable, "trace_episode.py", "--trial", str(tmp_path), "--wrapper-kwargs", "replan_patience=3"]
    refused = subprocess.run(command, cwd=ROOT / "benchmarks", capture_output=True, text=True, timeout=300)
    assert refused.returncode == 2 and "give them as --env-kwargs" in refused.stderr


def test_trace_refuses_a_noise_level_that_no_noise_wrapper_would_take(tmp_path):
    import yaml

    from sb3_plan import zoo

    entry = zoo.hyperparams("ddpg")["FetchPickAndPlace-v4"]
    entry["env_wrapper"] = [w for w in entry["env_wrapper"] if not (isinstance(w, dict) and zoo.NOISE in w)]
    (tmp_path / "config.yml").write_text(yaml.safe_dump({"FetchPickAndPlace-v4": entry}))
    command = [sys.executable, "trace_episode.py", "--trial", str(tmp_path), "--kappa", "0.04"]
    refused = subprocess.run(command, cwd=ROOT / "benchmarks", capture_output=True, text=True, timeout=300)
    assert refused.returncode == 2 and "has no sb3_plan.wrappers.ObservationNoiseWrapper" in refused.stderr


def test_carry_probe_tells_a_carry_that_meets_the_base_from_the_side_from_one_over_it():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from carry_probe import carry_record

    base = np.array([1.3, 0.7, 0.425])
    low = [(np.array([1.3 - dx, 0.7, 0.44]), base + [0.05 * (dx < 0.03), 0, 0]) for dx in (0.12, 0.08, 0.04, 0.0)]
    record = carry_record(low, placed=False)
    assert record["clearance"] == pytest.approx(0.44 - 0.425 - 0.05) and record["pushed"]  # met 3.5 cm low; pushed
    high = [(np.array([1.3 - dx, 0.7, 0.49]), base) for dx in (0.12, 0.04, 0.0)]
    record = carry_record(high, placed=True)
    assert record["clearance"] == pytest.approx(0.015) and not record["pushed"] and record["placed"]
    assert carry_record([(base + [0.2, 0, 0], base)], placed=False)["clearance"] is None  # never over the base


def test_rake_probe_steps_start_at_the_first_grasp_and_show_the_opening_of_the_hold():
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from sb3_plan.controllers import fetch_rake
    from sb3_plan.wrappers import PlannerSubgoalWrapper

    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import step_trace

    venv = VecNormalize(DummyVecEnv([lambda: PlannerSubgoalWrapper(gym.make("sb3_plan/FetchToolUse-v0"),
                                                                   domain_kwargs={"grasp": True})]))  # fmt: skip

    class Scripted:  # the scripted controller in an agent's place
        def predict(self, obs, deterministic=True):
            raw = {key: value[0] for key, value in venv.get_original_obs().items()}
            return fetch_rake(raw)[None], None

    lines = step_trace(Scripted(), venv, episodes=1)
    assert lines[0].split()[2] == "grasp_rake" and 10 < int(lines[0].split()[1]) < 20  # the grasp at about step 11
    dragging = [line for line in lines if line.split()[2] == "move_obj_to_target_by_rake"]
    assert dragging and all(abs(float(line.split("sum ")[1].split()[0]) - 0.0306) < 0.003 for line in dragging)


def test_rake_probe_losses_count_the_fallbacks_from_a_rake_step_by_the_atom_that_went():
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from sb3_plan.controllers import fetch_rake
    from sb3_plan.wrappers import PlannerSubgoalWrapper

    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import hold_losses
    from trace_episode import active_planner

    venv = VecNormalize(DummyVecEnv([lambda: PlannerSubgoalWrapper(gym.make("sb3_plan/FetchToolUse-v0"),
                                                                   domain_kwargs={"grasp": True})]))  # fmt: skip

    class Scripted:  # the scripted controller in an agent's place
        def predict(self, obs, deterministic=True):
            raw = {key: value[0] for key, value in venv.get_original_obs().items()}
            return fetch_rake(raw)[None], None

    class LetsGo(Scripted):  # and one that opens its fingers at the 5th step of the pull
        pulled = 0

        def predict(self, obs, deterministic=True):
            action, _ = super().predict(obs)
            if active_planner(venv).next_action == "move_obj_to_target_by_rake":
                self.pulled += 1
                action[0, 3] = 1.0 if self.pulled == 5 else action[0, 3]
            return action, None

    losses, rake_steps = hold_losses(Scripted(), venv, episodes=1)
    assert rake_steps > 20 and not losses  # the scripted pull keeps its hold
    losses, _ = hold_losses(LetsGo(), venv, episodes=1)
    assert losses == {"the fingers opened, commanded open, past the handle's width": 1}


def test_rake_probe_reads_the_finger_command_behind_the_switch_and_from_the_action_without_it():
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from sb3_plan.wrappers import GripperLatchWrapper, PlannerSubgoalWrapper

    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import fingers_commanded_closed

    def make(latch):
        env = gym.make("sb3_plan/FetchToolUse-v0")
        env = GripperLatchWrapper(env) if latch else env
        return VecNormalize(DummyVecEnv([lambda: PlannerSubgoalWrapper(env, domain_kwargs={"grasp": True})]))

    plain, latched = make(False), make(True)
    assert fingers_commanded_closed(plain, np.array([0, 0, 0, -0.1]))  # without the switch: the action's sign
    assert not fingers_commanded_closed(plain, np.ones(4))
    latched.reset()
    latched.step(np.array([[0, 0, 0, -1.0]]))  # switched closed
    assert fingers_commanded_closed(latched, np.array([0, 0, 0, 0.3]))  # +0.3 keeps the switch
    latched.step(np.array([[0, 0, 0, 1.0]]))
    assert not fingers_commanded_closed(latched, np.array([0, 0, 0, -0.3]))


def test_rake_probe_commands_show_any_positive_finger_command_opening_a_hold():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import COMMANDS, finger_commands

    last = {c: float(line.split()[-1]) for c, line in zip(COMMANDS, finger_commands(steps=3))}
    assert all(abs(last[c] - 0.0306) < 0.002 for c in COMMANDS if c < 0)  # every negative command holds
    assert all(last[c] > 0.09 for c in COMMANDS if c > 0)  # every positive one, +0.03 too, opens in 3 steps


def test_rake_probe_press_shows_a_drag_pressed_down_moving_the_rake_less_and_pushing_a_finger_open():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import DRAGS, pressed_drags

    lines = dict(zip(DRAGS, pressed_drags()))
    moved = {name: float(line.split("rake moved ")[1].split()[0]) for name, line in lines.items()}
    assert moved["sideways, pressing down"] < moved["sideways"] / 2
    last = [float(j) for j in lines["sideways, pressing down"].split()[-1].split("/")]
    assert min(last) < 0.002 and sum(last) > 0.04  # one finger shut, the other pushed open past the hold
    assert abs(sum(float(j) for j in lines["sideways"].split()[-1].split("/")) - 0.0306) < 0.002


def test_rake_probe_sweeps_find_the_straight_drag_behind_the_block_meeting_it_and_the_detour_clear_of_it():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import head_meets_block, straight_sweeps

    block = np.array([1.83, 0.75, 0.425])
    assert head_meets_block(np.array([1.55, 0.75]), np.array([2.0, 0.75]), block)  # through its centre
    assert not head_meets_block(np.array([1.55, 0.95]), np.array([2.0, 0.95]), block)  # 20 cm aside
    assert not head_meets_block(np.array([1.55, 0.75]), np.array([1.75, 0.75]), block)  # stops short of it
    straight, leg1, leg2 = (int(line.split(" on ")[1].split()[0]) for line in straight_sweeps(10))
    assert (straight, leg1, leg2) == (10, 0, 0)


def test_rake_probe_goal_sensitivity_is_large_for_a_controller_that_steers_and_zero_for_one_that_does_not():
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from sb3_plan.controllers import fetch_rake
    from sb3_plan.wrappers import PlannerSubgoalWrapper

    sys.path.insert(0, str(ROOT / "benchmarks"))
    from rake_probe import goal_sensitivity

    venv = VecNormalize(DummyVecEnv([lambda: PlannerSubgoalWrapper(gym.make("sb3_plan/FetchToolUse-v0"),
                                                                   domain_kwargs={"grasp": True})]))  # fmt: skip

    venv.training = False  # its statistics stay put, so normalising and back is exact

    class Steering:  # the scripted run, its arm steered toward the subgoal's gripper slot it is given
        def predict(self, obs, deterministic=True):
            raw = {key: value[0] for key, value in venv.unnormalize_obs(obs).items()}
            action = fetch_rake({key: value[0] for key, value in venv.get_original_obs().items()})
            action[:3] = np.clip(2 * (raw["desired_goal"][:3] - raw["achieved_goal"][:3]), -1, 1)
            return action[None], None

    class Still:  # one that does not move
        def predict(self, obs, deterministic=True):
            return np.zeros((1, 4)), None

    steering = goal_sensitivity(Steering(), venv, episodes=1)
    assert steering[("move_gripper_to_rake", "gripper", "x")] == pytest.approx(0.4, abs=0.02)  # gain 2 x 20 cm
    assert steering[("move_gripper_to_rake", "gripper", "y")] == pytest.approx(0.4, abs=0.02)
    assert steering[("move_gripper_to_rake", "rake", "x")] == pytest.approx(0.0, abs=0.02)
    assert set(goal_sensitivity(Still(), venv, episodes=1).values()) == {0.0}
