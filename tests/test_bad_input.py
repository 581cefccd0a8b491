"""Wrong input gets an error that names the problem and the fix (or, where it is no error, a warning)."""

import warnings

import gymnasium as gym
import numpy as np
import pytest

import sb3_plan  # noqa: F401  (registers the envs)
from sb3_plan import NoPlanError, PlanningDomain, Predicate, Slot
from sb3_plan.domains import blocks
from sb3_plan.planning import StripsAction, StripsDomain
from sb3_plan.wrappers import PlannerSubgoalWrapper

from stub_envs import PointGoalEnv, point_domain


def test_a_domain_of_fewer_blocks_than_the_env_is_refused():
    with pytest.raises(ValueError, match=r"no slot reads the env's desired_goal values \[6, 7, 8\]"):
        PlannerSubgoalWrapper(gym.make("sb3_plan/FetchStack2-v0"), blocks.domain(n_blocks=1, gripper_in_goal=True))


@pytest.mark.parametrize("threshold", [0.0, -0.1, float("nan")])
def test_predicate_thresholds_must_be_positive(threshold):
    with pytest.raises(ValueError, match="threshold must be > 0"):
        Predicate("(at_goal)", "point", lambda s, g: g["point"], threshold=threshold)


@pytest.mark.parametrize("limits", [{"max_nodes": 0}, {"max_nodes": -5}, {"time_limit": 0}, {"time_limit": -1.0}])
def test_search_limits_must_be_positive(limits):
    with pytest.raises(ValueError, match="must be"):
        PlannerSubgoalWrapper(PointGoalEnv(), point_domain(), **limits)


def test_a_search_limit_under_raise_raises():
    env = PlannerSubgoalWrapper(
        gym.make("sb3_plan/FetchStack3-v0"), "blocks", domain_kwargs={"n_blocks": 3, "gripper_in_goal": True},
        max_nodes=2, on_no_plan="raise",
    )  # fmt: skip
    with pytest.raises(NoPlanError, match="expanded more than 2 nodes.*raise max_nodes"):
        env.reset(seed=0)


def test_compute_reward_refuses_goals_of_the_wrong_length_or_nan():
    env = PlannerSubgoalWrapper(PointGoalEnv(), point_domain())
    good = np.zeros((4, 3))
    assert env.compute_reward(good, good, None).shape == (4,)
    with pytest.raises(ValueError, match=r"desired_goal has shape \(4, 2\).*3 values \(point\)"):
        env.compute_reward(good, np.zeros((4, 2)), None)
    bad = good.copy()
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match="achieved_goal holds NaN"):
        env.compute_reward(bad, good, None)


@pytest.mark.parametrize("domain", [3, {"n_blocks": 1}])
def test_domain_must_be_a_domain_or_its_name(domain):
    with pytest.raises(TypeError, match="PlanningDomain, the name of one"):
        PlannerSubgoalWrapper(PointGoalEnv(), domain)


def test_without_a_domain_the_envs_registered_one_is_taken_with_its_reach_test():
    env = PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"))
    assert env.domain.layout.names == ("gripper", "o1") and env.reach_requires_atoms  # the blocks domain's choice
    assert not PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"), reach_requires_atoms=False).reach_requires_atoms
    rooms = PlannerSubgoalWrapper(gym.make("sb3_plan/PointFourRooms-v0"))
    assert not rooms.reach_requires_atoms  # region atoms: nothing relational to check
    with pytest.raises(ValueError, match="no domain is registered for env None"):
        PlannerSubgoalWrapper(PointGoalEnv())


@pytest.mark.parametrize("patience", [2.5, -1, True, "2"])
def test_replan_patience_must_be_a_whole_number(patience):
    with pytest.raises(ValueError, match="replan_patience must be >= 0 and a whole number"):
        PlannerSubgoalWrapper(PointGoalEnv(), point_domain(), replan_patience=patience)


@pytest.mark.parametrize("n_blocks", ["2", 1.0, 0])
def test_n_blocks_must_be_an_int(n_blocks):
    with pytest.raises(ValueError, match="n_blocks must be an int >= 1"):
        blocks.domain(n_blocks=n_blocks)


def test_a_failing_target_names_its_predicate():
    strips = StripsDomain("point", [StripsAction("go", add=("(at_goal)",))], atoms=["(at_goal)"])
    slots = [Slot("point", ("achieved_goal", 0), ("desired_goal", 0), 0.05)]
    broken = Predicate("(at_goal)", "point", lambda s, g: g["point"] @ np.ones((2, 2)))  # (B, 3) @ (2, 2)
    with pytest.raises(ValueError, match=r"predicate '\(at_goal\)': its target function failed.*ValueError"):
        PlanningDomain.from_strips(strips, slots, [broken])


class SuccessNamed(PointGoalEnv):
    """The point env reporting its success under another name (or none)."""

    def __init__(self, key):
        super().__init__()
        self.key = key

    def step(self, action):
        obs, reward, terminated, truncated, info = super().step(action)
        success = info.pop("is_success")
        return obs, reward, terminated, truncated, ({self.key: 1.0 - success} if self.key else {})


def test_success_comes_from_success_key_or_the_mazes_success_and_else_warns_once():
    for key, kwargs in (("success", {}), ("solved", {"success_key": "solved"})):
        env = PlannerSubgoalWrapper(SuccessNamed(key), point_domain(), **kwargs)
        env.reset(seed=0)
        assert env.step(np.zeros(3, dtype=np.float32))[4]["is_success"] == 1.0  # the env's word, not the slots'
    env = PlannerSubgoalWrapper(SuccessNamed(None), point_domain())
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="no 'is_success' or 'success'.*judged by the slots"):
        assert env.step(np.zeros(3, dtype=np.float32))[4]["is_success"] == 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env.step(np.zeros(3, dtype=np.float32))  # once only


def test_domain_geometry_is_a_parameter_with_the_fetch_defaults():
    default, wider = blocks.domain(n_blocks=2), blocks.domain(n_blocks=2, block_size=0.06, grasp_offset=0.03)
    subgoal = np.zeros((1, 9))
    on = {p.atom: p for p in wider.abstraction.predicates}["(on o1 o2)"]
    assert np.allclose(on.target_of(wider.layout, subgoal, subgoal), [[0, 0, 0.06]])
    grip = {p.atom: p for p in default.abstraction.predicates}["(gripper_at o1)"]
    assert np.allclose(grip.target_of(default.layout, subgoal, subgoal), [[0, 0, 0.02]])
    tight = blocks.domain(n_blocks=2, threshold=0.02, thresholds={"gripper": 0.01, "(on o1 o2)": 0.03})
    assert tight.layout.thresholds.tolist() == [0.01, 0.02, 0.02]
    atoms = {p.atom: p.resolved_threshold(tight.layout) for p in tight.abstraction.predicates}
    assert atoms["(on o1 o2)"] == 0.03 and atoms["(on o2 o1)"] == 0.02
    with pytest.raises(ValueError, match=r"names no slot or atom.*'\(on o1 o9\)'"):
        blocks.domain(n_blocks=2, thresholds={"(on o1 o9)": 0.03})
    with pytest.raises(ValueError, match="block_size must be >= 0"):
        blocks.domain(block_size=-0.05)


def test_tool_use_thresholds_are_parameters():
    from sb3_plan.domains import tool_use

    assert tool_use.domain().layout.thresholds.tolist() == [0.02, 0.08, 0.03]  # the seed's
    assert tool_use.domain(thresholds={"rake": 0.05}).layout.thresholds.tolist() == [0.02, 0.05, 0.03]
    with pytest.raises(ValueError, match="unknown slots"):
        tool_use.domain(thresholds={"hammer": 0.1})
    wide_hold = tool_use.domain(grasp=True, thresholds={"fingers": 0.01})
    assert wide_hold.layout.thresholds.tolist() == [0.02, 0.08, 0.03, 0.01]
    with pytest.raises(ValueError, match=r"unknown slots \['fingers'\] \(the fingers slot exists only with grasp=True"):
        tool_use.domain(thresholds={"fingers": 0.01})
    with pytest.raises(ValueError, match=r"detour must clear the rake's head and the block: more than 0.1375 m"):
        tool_use.domain(grasp=True, detour=0.1)
