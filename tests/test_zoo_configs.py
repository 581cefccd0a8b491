"""The rl-zoo3 files hold the paper's settings for each task's own horizon and observation size."""

from pathlib import Path

import gymnasium as gym
import pytest
import yaml

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)

CONFIGS = Path(__file__).parents[1] / "zoo_configs"
DDPG_FILES = ("ddpg.yml", "ddpg_plain_her.yml")
TASKS = sorted(yaml.safe_load((CONFIGS / "ddpg.yml").read_text()))


def _entry(name: str, task: str) -> dict:
    return yaml.safe_load((CONFIGS / name).read_text())[task]


@pytest.fixture(scope="module")
def horizons_and_sizes():
    """Episode length and observation size of each task env."""
    found = {}
    for task in TASKS:
        env = gym.make(task)
        found[task] = (env.spec.max_episode_steps, env.observation_space["observation"].shape[0])
        env.close()
    return found


def test_every_task_has_a_planned_a_plain_and_a_tqc_entry():
    for name in ("ddpg_plain_her.yml", "tqc.yml"):
        assert sorted(yaml.safe_load((CONFIGS / name).read_text())) == TASKS, name


@pytest.mark.parametrize("name", DDPG_FILES)
def test_ddpg_settings_follow_the_horizon_and_the_observation(name, horizons_and_sizes):
    for task in TASKS:
        entry = _entry(name, task)
        horizon, size = horizons_and_sizes[task]
        policy_kwargs = eval(entry["policy_kwargs"])  # rl-zoo3 evaluates these strings the same way
        assert entry["gamma"] == pytest.approx(1 - 1 / horizon, abs=1e-5), task
        assert policy_kwargs["net_arch"] == [12 * size] * 3, task
        assert entry["gradient_steps"] == 15 * horizon // 50, task
        assert entry["buffer_size"] == min(5000 * horizon, 1_000_000), task  # the commented cap
        assert policy_kwargs["target_q_bounds"] == (-horizon, 0), task  # -1 / (1 - gamma)
        assert entry["policy"] == "sb3_plan.policies.TargetBoundedMultiInputPolicy", task


def test_planned_and_plain_differ_only_in_the_planner():
    for task in TASKS:
        planned, plain = _entry("ddpg.yml", task), _entry("ddpg_plain_her.yml", task)
        assert [next(iter(w)) for w in planned["env_wrapper"]][-1] == "sb3_plan.wrappers.PlannerSubgoalWrapper"
        assert plain["env_wrapper"] == planned["env_wrapper"][:-1], task
        differ = {key for key in planned.keys() | plain.keys() if planned.get(key) != plain.get(key)}
        assert differ <= {"env_wrapper", "callback"}, (task, differ)


@pytest.mark.parametrize("name", ["ddpg.yml", "tqc.yml"])
def test_planners_with_relational_atoms_require_them_for_a_reach(name):
    for task in TASKS:
        planner = _entry(name, task)["env_wrapper"][-1]["sb3_plan.wrappers.PlannerSubgoalWrapper"]
        relational = planner["domain"] in ("blocks", "tool_use")  # gripper_at oX, on oA oB, rake at block
        assert planner.get("reach_requires_atoms", False) == relational, (name, task)
