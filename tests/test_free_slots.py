"""subgoal_slots="free": a subgoal tests only the slots its atoms set, the mask inside the goal vectors."""

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from stable_baselines3 import DDPG, HerReplayBuffer
from stable_baselines3.common.env_checker import check_env

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan import PlanningDomain, Predicate, Slot
from sb3_plan.entities import FETCH_BLOCKS, check_spec
from sb3_plan.extractors import EntityExtractor
from sb3_plan.grounding import bound_slots
from sb3_plan.planning import StripsAction, StripsDomain
from sb3_plan.wrappers import ObjectCountMixture, PlannerSubgoalWrapper

from conftest import make_pick_and_place


def stack(n_blocks: int, **kwargs) -> PlannerSubgoalWrapper:
    return PlannerSubgoalWrapper(gym.make(f"sb3_plan/FetchStack{n_blocks}-v0"), subgoal_slots="free", **kwargs)


def test_the_goal_vectors_carry_the_mask_of_the_slots_the_subgoal_sets():
    env = stack(2)
    obs, _ = env.reset(seed=0)
    assert env.observation_space["desired_goal"].shape == (9 + 3,)
    assert env.observation_space.contains(obs)
    assert env.next_action.startswith("move_gripper_to_")  # sets the gripper only: the blocks are free
    np.testing.assert_array_equal(env.subgoal_mask, [True, False, False])
    np.testing.assert_array_equal(obs["desired_goal"][9:], [1.0, 0.0, 0.0])
    np.testing.assert_array_equal(obs["achieved_goal"][9:], obs["desired_goal"][9:])
    np.testing.assert_array_equal(obs["desired_goal"][:9], env.subgoal)
    check_env(env, warn=False)


def test_a_free_slot_may_be_anywhere_a_set_one_may_not():
    env = stack(2, reach_requires_atoms=False)
    obs, _ = env.reset(seed=0)
    achieved, desired = obs["achieved_goal"].copy(), obs["desired_goal"].copy()
    achieved[:3] = desired[:3]  # the gripper at its subgoal
    assert env.compute_reward(achieved, desired, None) == 0.0
    achieved[3:9] += 0.3  # both (free) blocks far from where they were
    assert env.compute_reward(achieved, desired, None) == 0.0
    achieved[0] += 0.1  # the set gripper slot away
    assert env.compute_reward(achieved, desired, None) == -1.0
    held = desired.copy()
    held[9:] = 1.0  # the same values with every slot tested: the moved blocks count
    achieved[0] -= 0.1
    assert env.compute_reward(achieved, held, None) == -1.0


def test_the_atoms_test_skips_atoms_on_free_slots():
    env = stack(2)  # reach_requires_atoms: the domain's (on)
    obs, _ = env.reset(seed=0)
    achieved, desired = obs["achieved_goal"].copy(), obs["desired_goal"].copy()
    achieved[:3] = desired[:3]
    desired[6:9] = desired[3:6] + [0, 0, 0.05]  # the free o2 slot reads "o2 on o1"; untested
    assert env.compute_reward(achieved, desired, None) == 0.0
    desired[10:] = 1.0  # tested, (on o2 o1) holds in the goal and not in the state
    assert env.compute_reward(achieved, desired, None) == -1.0


def test_batched_reward_equals_the_per_sample_reward():
    env = stack(2)
    rng = np.random.default_rng(0)
    obs, _ = env.reset(seed=1)
    achieved = obs["achieved_goal"] + np.concatenate([rng.normal(0, 0.02, (16, 9)), np.zeros((16, 3))], axis=1)
    desired = np.repeat(obs["desired_goal"][None], 16, axis=0)
    desired[:, 9:] = rng.integers(0, 2, (16, 3))
    batch = env.compute_reward(achieved, desired, None)
    assert batch.shape == (16,)
    assert [env.compute_reward(a, d, None) for a, d in zip(achieved, desired)] == list(batch)


def test_the_final_goal_leaves_the_slots_the_env_goal_leaves_free():
    env = make_pick_and_place(subgoal_slots="free")  # FetchPickAndPlace's goal says nothing of the gripper
    env.reset(seed=0)
    np.testing.assert_array_equal(env._goal_mask, [False, True])


def test_a_plan_state_that_sets_no_slot_is_refused():
    layout = make_pick_and_place().layout
    blocks = make_pick_and_place().domain.by_atom
    with pytest.raises(ValueError, match="binds no slot"):
        bound_slots(layout, blocks, [])
    np.testing.assert_array_equal(bound_slots(layout, blocks, ["(gripper_at o1)"]), [True, False])


def test_subgoal_slots_must_be_held_or_free():
    with pytest.raises(ValueError, match="'held' or 'free'"):
        make_pick_and_place(subgoal_slots="loose")


def test_compute_reward_names_the_masked_size():
    env = stack(1)
    with pytest.raises(ValueError, match="and a mask of 2"):
        env.compute_reward(np.zeros(6), np.zeros(6), None)


def test_her_relabels_masked_goals_with_the_wrappers_reward(tmp_path):
    env = stack(1)
    model = DDPG(
        "MultiInputPolicy", env, replay_buffer_class=HerReplayBuffer, learning_starts=100, batch_size=32,
        policy_kwargs=dict(net_arch=[32]), seed=0,
    )  # fmt: skip
    model.learn(300)
    buffer = model.replay_buffer
    samples = buffer.sample(64)
    obs = {k: v.numpy() for k, v in samples.next_observations.items()}
    expected = env.compute_reward(obs["achieved_goal"], obs["desired_goal"], None)
    np.testing.assert_array_equal(samples.rewards.numpy().ravel(), expected)
    assert set(np.unique(obs["desired_goal"][:, 6:])) <= {0.0, 1.0}


def test_entity_tokens_carry_each_slot_mask_and_weights_serve_both_counts():
    one, three = stack(1), stack(3)
    layout = check_spec(FETCH_BLOCKS, three.observation_space)
    assert layout.masked
    assert list(layout.goal[0]) == [0, 1, 2, 12] and list(layout.goal[2]) == [6, 7, 8, 14]
    small, large = EntityExtractor(one.observation_space), EntityExtractor(three.observation_space)
    large.load_state_dict(small.state_dict())
    obs, _ = three.reset(seed=0)
    features = large({k: th.as_tensor(v[None], dtype=th.float32) for k, v in obs.items()})
    assert features.shape == (1, large.features_dim)


def test_the_mixture_repeats_the_last_objects_slot_and_mask_for_absent_objects():
    mixture = ObjectCountMixture([stack(1), stack(2)], entities="fetch_blocks")
    for seed in range(6):
        obs, info = mixture.reset(seed=seed)
        if info["n_objects"] == 1:
            break
    assert info["n_objects"] == 1
    assert obs["desired_goal"][-1] == obs["desired_goal"][-2]  # the absent block's mask repeats block 1's
    for action in np.random.default_rng(0).uniform(-1, 1, (30, 4)).astype(np.float32):
        obs, reward, *_ = mixture.step(action)  # the one-block env's own reward
        assert mixture.compute_reward(obs["achieved_goal"], obs["desired_goal"]) == reward


def test_a_push_that_frees_the_gripper_is_reached_only_with_free_slots():
    domain = _slide_domain()
    for slots, reachable in (("held", False), ("free", True)):
        env = PlannerSubgoalWrapper(_TwoPoints(), domain, subgoal_slots=slots)
        obs, _ = env.reset(seed=0)
        obs, *_ = env.step(np.array([0.5, 0.0], dtype=np.float32))  # the hand to the puck: now the push
        assert env.next_action == "push"
        achieved = env.plan.subgoal.copy()
        achieved[0] += 0.5  # the hand ends elsewhere, the puck at its target
        reward = env.compute_reward(
            env.layout.with_mask(achieved, env.subgoal_mask) if slots == "free" else achieved,
            obs["desired_goal"], None,
        )  # fmt: skip
        assert (reward == 0.0) == reachable


class _TwoPoints(gym.Env):
    """A hand and a puck on a line; the hand moves, and carries the puck it touches."""

    def __init__(self):
        box, goal = (gym.spaces.Box(-np.inf, np.inf, (n,), np.float64) for n in (2, 1))
        self.observation_space = gym.spaces.Dict({"observation": box, "achieved_goal": box, "desired_goal": goal})
        self.action_space = gym.spaces.Box(-1.0, 1.0, (2,), np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.state = np.array([0.0, 0.5])
        return self._obs(), {}

    def step(self, action):
        self.state[0] += float(action[0])
        return self._obs(), 0.0, False, False, {"is_success": 0.0}

    def _obs(self):
        return {"observation": self.state.copy(), "achieved_goal": self.state.copy(), "desired_goal": np.array([2.0])}


def _slide_domain() -> PlanningDomain:
    strips = StripsDomain(
        "slide",
        [
            StripsAction("reach", add=("(hand_at_puck)",)),
            StripsAction("push", pre=("(hand_at_puck)",), add=("(puck_at_target)",), delete=("(hand_at_puck)",)),
        ],
    )
    slots = [
        Slot("hand", ("achieved_goal", 0), None, 0.05, dim=1),
        Slot("puck", ("achieved_goal", 1), ("desired_goal", 0), 0.05, dim=1),
    ]
    predicates = [
        Predicate("(hand_at_puck)", "hand", lambda s, g: s["puck"]),
        Predicate("(puck_at_target)", "puck", lambda s, g: g["puck"]),
    ]
    return PlanningDomain.from_strips(strips, slots, predicates)
