import functools

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from stable_baselines3.common.env_checker import check_env
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan import NoPlanError, PlanningDomain, Predicate, Slot
from sb3_plan.planning import StripsAction, StripsDomain
from sb3_plan.wrappers import PlannerSubgoalWrapper

from conftest import make_pick_and_place
from stub_envs import PointGoalEnv, point_domain

NUMERIC_INFO = (
    "is_success",
    "plan_length",
    "plan_found",
    "subgoal_is_final_goal",
    "subgoals_reached",
    "plan_progress",
    "subgoal_switched",
    "episode_no_plan",
    "planner_time",
    "planner_cache_hits",
    "planner_cache_misses",
)


def test_spaces_are_declared_and_observations_fit(pick_and_place):
    space = pick_and_place.observation_space
    assert space["achieved_goal"].shape == space["desired_goal"].shape == (6,)
    assert space["observation"] == pick_and_place.env.observation_space["observation"]
    obs, info = pick_and_place.reset(seed=0)
    assert space.contains(obs)
    for _ in range(5):
        obs, reward, *_, info = pick_and_place.step(pick_and_place.action_space.sample())
        assert space.contains(obs)
    for key in NUMERIC_INFO:
        assert isinstance(info[key], (int, float, bool, np.number)), key


def test_passes_sb3_check_env(pick_and_place):
    check_env(pick_and_place, warn=False)


def test_first_subgoal_puts_the_gripper_at_the_block(pick_and_place):
    obs, info = pick_and_place.reset(seed=3)
    block = obs["achieved_goal"][3:]
    np.testing.assert_allclose(obs["desired_goal"][:3], block + [0, 0, 0.02])
    np.testing.assert_array_equal(obs["desired_goal"][3:], block)
    assert info["plan_length"] == 2 and pick_and_place.next_action == "move_gripper_to_o1"


def test_seeded_reset_is_reproducible():
    a, b = make_pick_and_place(), make_pick_and_place()
    actions = np.random.default_rng(0).uniform(-1, 1, (20, 4)).astype(np.float32)
    for env in (a, b):
        env.reset(seed=11)
    oa, _ = a.reset(seed=5)
    ob, _ = b.reset(seed=5)
    for action in actions:
        for key in oa:
            np.testing.assert_array_equal(oa[key], ob[key])
        oa, *_ = a.step(action)
        ob, *_ = b.step(action)


@settings(max_examples=60, deadline=None)
@given(
    arrays(np.float64, (8, 6), elements=st.floats(-0.1, 0.1)),
    arrays(np.float64, (8, 6), elements=st.floats(-0.1, 0.1)),
)
def test_vectorised_reward_equals_per_sample_reward(achieved, desired):
    env = _shared_env(reach_requires_atoms=False)  # the paper's reward: every slot within its threshold
    batch = env.compute_reward(achieved, desired, [{}] * 8)
    assert batch.shape == (8,)
    for i in range(8):
        single = env.compute_reward(achieved[i], desired[i], {})
        assert batch[i] == single
        per_slot = np.linalg.norm((achieved[i] - desired[i]).reshape(2, 3), axis=1)
        assert single == (0.0 if np.all(per_slot < 0.025) else -1.0)


@settings(max_examples=60, deadline=None)
@given(
    arrays(np.float64, (8, 6), elements=st.floats(-0.05, 0.05)),
    arrays(np.float64, (8, 6), elements=st.floats(-0.05, 0.05)),
)
def test_reach_requires_atoms_vectorises_and_only_takes_zeros_away(achieved, desired):
    strict, plain = _shared_env(reach_requires_atoms=True), _shared_env(reach_requires_atoms=False)
    batch = strict.compute_reward(achieved, desired, None)
    assert batch.shape == (8,)
    assert all(batch[i] == strict.compute_reward(achieved[i], desired[i], None) for i in range(8))
    assert np.all(batch <= plain.compute_reward(achieved, desired, None))


@functools.cache
def _shared_env(**wrapper_kwargs):
    return make_pick_and_place(**wrapper_kwargs)


def test_reward_and_success_follow_the_subgoal_and_the_final_goal():
    wrapped, raw = make_pick_and_place(), gym.make("FetchPickAndPlace-v4")
    wrapped.reset(seed=2)
    raw.reset(seed=2)
    for action in np.random.default_rng(2).uniform(-1, 1, (60, 4)).astype(np.float32):
        obs, reward, terminated, truncated, info = wrapped.step(action)
        _, _, _, _, raw_info = raw.step(action)
        assert reward == wrapped.compute_reward(obs["achieved_goal"], obs["desired_goal"], info)
        assert info["is_success"] == raw_info["is_success"]
        if terminated or truncated:
            break


def test_subgoal_changes_only_when_the_abstract_state_changes(pick_and_place):
    obs, _ = pick_and_place.reset(seed=4)
    state = pick_and_place.abstract_state
    for action in np.random.default_rng(4).uniform(-1, 1, (50, 4)).astype(np.float32):
        previous = obs["desired_goal"]
        obs, _, _, truncated, info = pick_and_place.step(action)
        if pick_and_place.abstract_state == state:
            np.testing.assert_array_equal(obs["desired_goal"], previous)
            assert not info["subgoal_switched"]
        state = pick_and_place.abstract_state
        if truncated:
            break


def test_domain_by_name():
    env = PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"), "blocks", domain_kwargs={"n_blocks": 1})
    assert env.domain.layout.names == ("gripper", "o1")
    with pytest.raises(KeyError, match="unknown domain 'tower'; known domains: \\['blocks'"):
        PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"), "tower")
    with pytest.raises(ValueError, match="only used when domain is given by name"):
        PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"), env.domain, domain_kwargs={"n_blocks": 1})


def test_env_without_a_dict_goal_observation_is_rejected():
    with pytest.raises(TypeError, match="Dict with keys \\('observation', 'achieved_goal', 'desired_goal'\\)"):
        PlannerSubgoalWrapper(gym.make("Pendulum-v1"), point_domain())


def test_slot_beyond_the_env_goal_is_rejected():
    from sb3_plan.domains import blocks

    with pytest.raises(ValueError, match="slot 'o2'.*achieved_goal\\[3:6\\].*only 3 values"):
        PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"), blocks.domain(n_blocks=2))


def test_nan_observation_raises_naming_the_entry():
    env = PlannerSubgoalWrapper(PointGoalEnv(nan_at_step=3), point_domain())
    env.reset(seed=0)
    env.step(env.action_space.sample())
    env.step(env.action_space.sample())
    with pytest.raises(ValueError, match="observation\\[\\[1\\]\\] is NaN or inf"):
        env.step(env.action_space.sample())


def test_no_plan_falls_back_to_the_final_goal_and_counts_it():
    env = PlannerSubgoalWrapper(PointGoalEnv(), point_domain(reachable=False))
    with pytest.warns(UserWarning, match="no plan from S=\\[\\] to G=\\['\\(at_goal\\)'\\]"):
        obs, info = env.reset(seed=0)
    np.testing.assert_array_equal(obs["desired_goal"], env.unwrapped.goal)
    assert info["plan_found"] is False and info["subgoal_is_final_goal"] and info["episode_no_plan"] == 1
    assert env.no_plan_count == 1


def test_no_plan_can_raise():
    env = PlannerSubgoalWrapper(PointGoalEnv(), point_domain(reachable=False), on_no_plan="raise")
    with pytest.raises(NoPlanError, match="no plan from S=\\[\\] to G="):
        env.reset(seed=0)


def test_goal_already_holding_gives_the_final_goal_as_subgoal():
    env = PlannerSubgoalWrapper(PointGoalEnv(), point_domain())
    obs, info = env.reset(seed=0)
    assert info["plan_length"] == 1 and not info["subgoal_is_final_goal"]
    env.unwrapped.pos = env.unwrapped.goal.copy()
    obs, reward, _, _, info = env.step(np.zeros(3, dtype=np.float32))
    assert info["plan_length"] == 0 and info["subgoal_is_final_goal"] and info["plan_found"]
    assert reward == 0.0 and info["subgoals_reached"] == 1 and info["plan_progress"] == 1


def _visit(env, positions) -> dict:
    for pos in positions:
        env.unwrapped.pos = np.asarray(pos, dtype=float)
        *_, info = env.step(np.zeros(3, dtype=np.float32))
    return info


@pytest.mark.parametrize("vec_cls", [DummyVecEnv, SubprocVecEnv])
def test_runs_under_vec_envs(vec_cls):
    vec = vec_cls([make_pick_and_place, make_pick_and_place])
    try:
        vec.seed(0)
        obs = vec.reset()
        assert obs["desired_goal"].shape == (2, 6)
        for _ in range(3):
            obs, rewards, dones, infos = vec.step(np.zeros((2, 4), dtype=np.float32))
        rewards = vec.env_method("compute_reward", obs["achieved_goal"], obs["desired_goal"], infos, indices=[0])[0]
        assert rewards.shape == (2,)
        assert all("planner_cache_hits" in info for info in infos)
    finally:
        vec.close()


def test_search_limit_falls_back_to_the_final_goal_and_is_counted():
    env = PlannerSubgoalWrapper(
        gym.make("sb3_plan/FetchStack3-v0"),
        "blocks",
        domain_kwargs={"n_blocks": 3, "gripper_in_goal": True},
        max_nodes=2,
    )
    obs, info = env.reset(seed=0)
    assert info["plan_found"] is False and info["subgoal_is_final_goal"]
    assert env.search_limit_count == 1 and env.no_plan_count == 0
    np.testing.assert_array_equal(obs["desired_goal"], env.final_goal)


def _pad_domain() -> PlanningDomain:
    """'Point next to the pad' (a relational atom), then 'pad at its goal'."""
    near_pad = lambda s, g: np.repeat(s["pad"], 2, axis=-1)  # noqa: E731
    return PlanningDomain.from_strips(
        StripsDomain(
            "pad",
            [
                StripsAction("go_near", add=("(near)",)),
                StripsAction("go_goal", pre=("(near)",), add=("(at_goal)",)),
            ],
            atoms=["(near)", "(at_goal)"],
        ),
        [
            Slot("point", ("achieved_goal", 0), ("desired_goal", 0), 0.05, dim=2),
            Slot("pad", ("achieved_goal", 2), ("desired_goal", 2), 0.05, dim=1),
        ],
        [Predicate("(near)", "point", near_pad), Predicate("(at_goal)", "pad", lambda s, g: g["pad"])],
    )


def _stale_step(**wrapper_kwargs):
    """Ground 'near' at the pad's spot, move the pad, and put the point on the stale spot:
    within 0.05 of the subgoal, not of the pad."""
    env = PlannerSubgoalWrapper(PointGoalEnv(), _pad_domain(), **wrapper_kwargs)
    env.reset(seed=0)
    env.unwrapped.goal = np.full(3, 0.8)
    _visit(env, [[0.5, 0.5, 0.0]])
    assert env.next_action == "go_near"
    env.unwrapped.pos = np.array([-0.03, -0.03, 0.04])
    return env, env.step(np.zeros(3, dtype=np.float32))


def test_without_the_atoms_test_a_stale_subgoal_is_kept_and_paid():
    env, (obs, reward, _, _, info) = _stale_step()  # a user domain: reach_requires_atoms off by default
    assert not env.reach_requires_atoms and not info["subgoal_switched"] and reward == 0.0


def _near_the_pad(**wrapper_kwargs):
    env = PlannerSubgoalWrapper(PointGoalEnv(), _pad_domain(), **wrapper_kwargs)
    env.reset(seed=0)
    env.unwrapped.goal = np.full(3, 0.8)
    _visit(env, [[0.5, 0.5, 0.0], [0.0, 0.0, 0.0]])  # a new goal (re-planned from S = {}), then next to the pad
    assert env.next_action == "go_goal" and env.plan.kept == {"(near)"}
    return env


OFF, ON = [0.5, 0.5, 0.0], [0.0, 0.0, 0.0]  # away from the pad, next to it


def test_plan_progress_does_not_count_an_atom_lost_and_won_back():
    env = _near_the_pad()
    info = _visit(env, [OFF, ON] * 2 + [OFF])  # the kept atom lost (re-planned back to it) and won, twice
    assert info["subgoals_reached"] == 3 and info["plan_progress"] == 1 and info["plan_length"] == 2


def test_replan_patience_lets_an_atom_flicker_and_replans_once_the_change_lasts():
    impatient = _near_the_pad()
    assert _visit(impatient, [OFF])["subgoal_switched"] and impatient.next_action == "go_near"
    patient = _near_the_pad(replan_patience=2)
    flicker = [_visit(patient, [pos]) for pos in (OFF, OFF, ON)]
    assert not any(i["subgoal_switched"] for i in flicker) and patient.next_action == "go_goal"
    lasting = [_visit(patient, [OFF])["subgoal_switched"] for _ in range(3)]
    assert lasting == [False, False, True]  # re-planned once the loss had lasted more than 2 steps


def test_settle_steps_moves_on_only_once_the_subgoal_has_been_reached_for_longer():
    envs = []
    for settle in (0, 2):
        env = PlannerSubgoalWrapper(PointGoalEnv(), _pad_domain(), settle_steps=settle)
        env.reset(seed=0)
        env.unwrapped.goal = np.full(3, 0.8)
        _visit(env, [OFF])  # a new goal: re-planned from S = {}
        assert env.next_action == "go_near"
        envs.append(env)
    hasty, settling = envs
    assert _visit(hasty, [ON])["subgoal_switched"] and hasty.next_action == "go_goal"
    passing = [_visit(settling, [pos])["subgoal_switched"] for pos in (ON, ON, OFF)]  # reached, then gone
    assert passing == [False, False, False] and settling.next_action == "go_near"
    resting = [_visit(settling, [ON])["subgoal_switched"] for _ in range(3)]
    assert resting == [False, False, True] and settling.next_action == "go_goal"


def test_settle_actions_settles_only_the_actions_it_names():
    for pattern, first_settles in (("go_goal", False), ("go_", True)):
        env = PlannerSubgoalWrapper(PointGoalEnv(), _pad_domain(), settle_steps=2, settle_actions=pattern)
        env.reset(seed=0)
        env.unwrapped.goal = np.full(3, 0.8)
        _visit(env, [OFF])
        assert env.next_action == "go_near"
        moved_on = _visit(env, [ON])["subgoal_switched"]
        assert moved_on != first_settles and env.next_action == ("go_near" if first_settles else "go_goal")


def test_settle_steps_must_be_a_whole_number_of_steps():
    with pytest.raises(ValueError, match="settle_steps must be >= 0 and a whole number"):
        PlannerSubgoalWrapper(PointGoalEnv(), _pad_domain(), settle_steps=1.5)
    with pytest.raises(ValueError, match="settle_actions must be a regular expression or None, got '\\('"):
        PlannerSubgoalWrapper(PointGoalEnv(), _pad_domain(), settle_steps=2, settle_actions="(")


def test_reach_requires_atoms_pays_nothing_for_a_stale_subgoal_and_keeps_it():
    env, (obs, reward, _, _, info) = _stale_step(reach_requires_atoms=True)
    assert not info["subgoal_switched"] and reward == -1.0 and info["subgoals_reached"] == 0
    np.testing.assert_allclose(obs["desired_goal"], [0.0, 0.0, 0.0])
    assert env.compute_reward(obs["achieved_goal"], obs["desired_goal"], info) == reward
    # Near the pad's new spot and still within the subgoal's thresholds: the atom holds, 0 is paid.
    # Batched as HER calls it, and a relabelled goal (a state where 'near' is false) asks nothing more.
    achieved = np.array([[-0.03, -0.03, 0.04], [0.02, 0.02, 0.03], [0.5, 0.5, 0.0]])
    desired = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.51, 0.5, 0.0]])
    np.testing.assert_array_equal(env.compute_reward(achieved, desired, None), [-1.0, 0.0, 0.0])


def test_a_fetch_env_without_markers_of_its_own_renders_the_subgoal():
    env = PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4", render_mode="rgb_array"))
    plain = gym.make("FetchPickAndPlace-v4", render_mode="rgb_array")
    env.reset(seed=0)
    plain.reset(seed=0)
    marked, unmarked = env.render(), plain.render()
    assert marked.shape == unmarked.shape
    changed = np.abs(marked.astype(int) - unmarked.astype(int)).sum(axis=-1) > 30
    assert changed.sum() > 20  # the sphere at the gripper's subgoal, 2 cm above the block
    assert np.array_equal(env.render(), marked)  # markers do not pile up from frame to frame
