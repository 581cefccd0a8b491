"""What every sb3_plan env promises: seeded resets reproduce, check_env passes wrapped, and the
grounding invariant holds on states the env itself produces."""

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_checker import check_env

import sb3_plan  # noqa: F401
import sb3_plan.domains
from sb3_plan.envs import PAIRED_DOMAINS
from sb3_plan.grounding import ground_subgoal
from sb3_plan.wrappers import PlannerSubgoalWrapper

IDS = sorted(PAIRED_DOMAINS)


def test_every_registered_env_pairs_with_a_domain():
    assert set(IDS) == {
        "sb3_plan/FetchStack1-v0",
        "sb3_plan/FetchStack2-v0",
        "sb3_plan/FetchStack3-v0",
        "sb3_plan/FetchStack4-v0",
        "sb3_plan/FetchToolUse-v0",
        "sb3_plan/PointFourRooms-v0",
        "sb3_plan/PointRooms2x3-v0",
        "sb3_plan/AntFourRooms-v0",
    }


@pytest.mark.parametrize("env_id", IDS)
def test_seeded_reset_reproduces(env_id):
    a, b = gym.make(env_id), gym.make(env_id)
    oa, _ = a.reset(seed=5)
    b.reset(seed=99)
    ob, _ = b.reset(seed=5)
    for key in oa:
        np.testing.assert_array_equal(oa[key], ob[key])


@pytest.mark.parametrize("env_id", IDS)
def test_wrapped_env_passes_check_env_with_its_domain_by_name(env_id):
    name, kwargs = PAIRED_DOMAINS[env_id]
    check_env(PlannerSubgoalWrapper(gym.make(env_id), name, domain_kwargs=kwargs), warn=False)


@pytest.mark.parametrize("env_id", IDS)
@pytest.mark.parametrize("seed", range(3))
def test_grounding_invariant_on_env_states(env_id, seed):
    domain = sb3_plan.domains.for_env(env_id)
    env = PlannerSubgoalWrapper(gym.make(env_id), domain)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    for _ in range(int(rng.integers(0, 30))):
        obs, *_ = env.step(env.action_space.sample())
    achieved, final = obs["achieved_goal"], env.final_goal
    plan = env.planner.plan(env.abstract_state, env.goal_atoms)
    assert plan is not None
    for state in plan.states[1:]:
        subgoal = ground_subgoal(domain.layout, domain.by_atom, state, achieved, final)
        bound = {a for a in state if a in domain.by_atom}
        assert bound <= domain.abstraction.state(subgoal, final)
