"""The object-centric agent: entity layouts, the attention extractor, carrying an agent across counts."""

import json

import numpy as np
import pytest
import torch as th
from gymnasium import spaces
from stable_baselines3 import DDPG, SAC, TD3
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from sb3_plan.curriculum import CarryAgentCallback, StopOnSuccessCallback, carry_normalization, load_agent
from sb3_plan.entities import FETCH_BLOCKS, EntitySpec, map_per_entity
from sb3_plan.extractors import EntityExtractor
from sb3_plan.wrappers import ObjectCountMixture

from stub_envs import FetchShapedEnv

# A Fetch block task's observation, group by group: (values, whether the group repeats per block)
OBSERVATION_GROUPS = ((3, False), (3, True), (3, True), (2, False), (3, True), (3, True), (3, True), (3, False),
                      (2, False))  # fmt: skip


def block_index(n_source: int, blocks: list[int]) -> dict[str, np.ndarray]:
    """Per key, the source index of each value of a flat layout whose block j is the source's block
    ``blocks[j]``, written out group by group: the reference the entity layouts are checked against."""
    observation, at = [], 0
    for width, per_block in OBSERVATION_GROUPS:
        if per_block:
            observation += [at + width * b + k for b in blocks for k in range(width)]
        else:
            observation += list(range(at, at + width))
        at += width * (n_source if per_block else 1)
    goal = np.array([0, 1, 2] + [3 + 3 * b + k for b in blocks for k in range(3)])
    return {"observation": np.array(observation), "achieved_goal": goal, "desired_goal": goal.copy()}


def fetch_space(n_blocks):
    return FetchShapedEnv(n_blocks).observation_space


def batch(space, size=5, seed=0):
    rng = np.random.default_rng(seed)
    return {key: th.as_tensor(rng.normal(size=(size, *sub.shape)), dtype=th.float32) for key, sub in space.items()}


def test_fetch_blocks_layout_puts_each_block_value_in_its_token():
    layout = FETCH_BLOCKS.resolve(fetch_space(2))
    assert layout.names == ("robot", "object0", "object1") and layout.n_objects == 2
    assert layout.observation[0].tolist() == [0, 1, 2, 15, 16, 35, 36, 37, 38, 39]  # gripper, fingers, velocities
    # block 2's values, as the flat layout has them
    block2 = block_index(2, [1])["observation"]
    assert layout.observation[2].tolist() == sorted(set(block2) - set(layout.observation[0].tolist()))
    assert [ix.tolist() for ix in layout.goal] == [[0, 1, 2], [3, 4, 5], [6, 7, 8]]


def test_entity_spec_names_what_does_not_fit():
    with pytest.raises(ValueError, match=r"10 \+ 15 x n values"):
        FETCH_BLOCKS.resolve(
            spaces.Dict({k: spaces.Box(-1, 1, (7,)) for k in ("observation", "achieved_goal", "desired_goal")})
        )
    wrong_goal = spaces.Dict({"observation": spaces.Box(-1, 1, (40,)), "achieved_goal": spaces.Box(-1, 1, (6,)),
                              "desired_goal": spaces.Box(-1, 1, (6,))})  # fmt: skip
    with pytest.raises(ValueError, match="goal slots"):
        FETCH_BLOCKS.resolve(wrong_goal)
    with pytest.raises(ValueError, match="own no observation group"):
        EntitySpec(observation=((3, "robot"), (3, "*")), goal=("rake", "*")).resolve(
            spaces.Dict({k: spaces.Box(-1, 1, (6,)) for k in ("observation", "achieved_goal", "desired_goal")})
        )
    with pytest.raises(ValueError, match="per object"):
        EntitySpec(observation=((3, "robot"),), goal=("robot",))
    with pytest.raises(ValueError, match="unknown entity spec"):
        EntitySpec.from_kwargs("fetch_cubes")
    with pytest.raises(TypeError, match="goal env's Dict"):
        EntityExtractor(spaces.Box(-1, 1, (3,)))


def test_spec_from_yaml_fields_equals_the_named_one():
    fields = {"observation": [list(g) for g in FETCH_BLOCKS.observation], "goal": list(FETCH_BLOCKS.goal)}
    assert EntitySpec.from_kwargs(fields) == FETCH_BLOCKS


def test_heterogeneous_entities_each_get_their_kind():
    spec = EntitySpec(observation=((3, "robot"), (3, "rake"), (3, "*"), (2, "robot")), goal=("robot", "rake", "*"))
    space = spaces.Dict({"observation": spaces.Box(-1, 1, (11,)), "achieved_goal": spaces.Box(-1, 1, (9,)),
                         "desired_goal": spaces.Box(-1, 1, (9,))})  # fmt: skip
    layout = spec.resolve(space)
    assert layout.names == ("robot", "rake", "object0") and layout.kinds == ("robot", "rake", "*")
    assert layout.observation[0].tolist() == [0, 1, 2, 9, 10]
    extractor = EntityExtractor(space, entities=spec)
    assert extractor(batch(space)).shape == (5, extractor.features_dim)


def test_a_goal_slot_of_another_width_goes_to_its_owner_and_its_mask_after_all_values():
    spec = EntitySpec(observation=((3, "robot"), (3, "*")), goal=("robot", "*", ("robot", 2)))
    values = spaces.Dict({"observation": spaces.Box(-1, 1, (9,)), "achieved_goal": spaces.Box(-1, 1, (11,)),
                          "desired_goal": spaces.Box(-1, 1, (11,))})  # fmt: skip
    layout = spec.resolve(values)  # two objects: robot xyz, o0, o1, the robot's 2-d slot
    assert [ix.tolist() for ix in layout.goal] == [[0, 1, 2, 9, 10], [3, 4, 5], [6, 7, 8]] and not layout.masked
    masked = spaces.Dict({**values.spaces, "achieved_goal": spaces.Box(-1, 1, (15,)),
                          "desired_goal": spaces.Box(-1, 1, (15,))})  # fmt: skip
    layout = spec.resolve(masked)
    assert [ix.tolist() for ix in layout.goal] == [[0, 1, 2, 9, 10, 11, 14], [3, 4, 5, 12], [6, 7, 8, 13]]
    extractor = EntityExtractor(masked, entities=spec)
    assert extractor(batch(masked)).shape == (5, extractor.features_dim)
    assert (
        EntitySpec.from_kwargs({"observation": [[3, "robot"], [3, "*"]], "goal": ["robot", "*", ["robot", 2]]}) == spec
    )
    with pytest.raises(ValueError, match="goal slot needs a width > 0"):
        EntitySpec(observation=((3, "robot"), (3, "*")), goal=("robot", ("robot", 0)))
    with pytest.raises(ValueError, match="take 11 .15 with their mask"):
        spec.resolve(spaces.Dict({**values.spaces, "achieved_goal": spaces.Box(-1, 1, (9,)),
                                  "desired_goal": spaces.Box(-1, 1, (9,))}))  # fmt: skip


RELATIONAL = {"token_layers": (32,), "robot_context": True}


@pytest.mark.parametrize("kwargs", [{}, {"attention_layers": 1}, RELATIONAL])
def test_features_ignore_the_order_of_the_objects(kwargs):
    space = fetch_space(3)
    extractor = EntityExtractor(space, **kwargs)
    obs = batch(space)
    order = [2, 0, 1]
    permuted = {key: value[:, block_index(3, order)[key]] for key, value in obs.items()}
    assert th.allclose(extractor(obs), extractor(permuted), atol=1e-5)
    moved = {**obs, "desired_goal": obs["desired_goal"] + 1.0}
    assert not th.allclose(extractor(obs), extractor(moved))


@pytest.mark.parametrize("kwargs", [{}, {"attention_layers": 1}, {"attention_layers": 2}, RELATIONAL])
def test_the_same_weights_serve_every_object_count(kwargs):
    one = EntityExtractor(fetch_space(1), **kwargs)
    three = EntityExtractor(fetch_space(3), **kwargs)
    three.load_state_dict(one.state_dict())  # strict: the same parameters, whatever the count
    assert one(batch(fetch_space(1))).shape == three(batch(fetch_space(3))).shape


def test_robot_context_gives_every_token_the_robots_values_and_bad_widths_are_named():
    space = fetch_space(2)
    plain, relational = EntityExtractor(space), EntityExtractor(space, **RELATIONAL)
    obs = batch(space)
    tokens, own = relational.tokens(obs), plain.tokens(obs)
    assert th.equal(tokens[..., : own.shape[2]], own)
    assert all(th.equal(tokens[:, i, own.shape[2] :], own[:, 0]) for i in range(3))  # the robot's, in each
    assert [layer.out_features for layer in relational.token_net if isinstance(layer, th.nn.Linear)] == [64]
    with pytest.raises(ValueError, match=r"every token_layers width \(\(0,\)\) > 0"):
        EntityExtractor(space, token_layers=(0,))


def test_map_per_entity_repeats_the_last_object_for_new_ones():
    one, two = FETCH_BLOCKS.resolve(fetch_space(1)), FETCH_BLOCKS.resolve(fetch_space(2))
    assert map_per_entity(one, two, "desired_goal").tolist() == [0, 1, 2, 3, 4, 5, 3, 4, 5]
    assert map_per_entity(one, two, "observation").tolist() == block_index(1, [0, 0])["observation"].tolist()
    assert map_per_entity(two, two, "observation").tolist() == list(range(40))


def entity_model(algo, n_blocks, seed=0, **kwargs):
    venv = VecNormalize(DummyVecEnv([lambda: FetchShapedEnv(n_blocks)]), norm_reward=False)
    policy_kwargs = {"net_arch": [16], "features_extractor_class": EntityExtractor,
                     "features_extractor_kwargs": {"embed_dim": 8, "n_heads": 2}}  # fmt: skip
    return algo("MultiInputPolicy", venv, policy_kwargs=policy_kwargs, learning_starts=10, seed=seed, **kwargs), venv


@pytest.mark.parametrize("algo", [DDPG, TD3, SAC])
def test_an_agent_saved_on_one_block_loads_unchanged_on_three(tmp_path, algo):
    source, source_venv = entity_model(algo, 1)
    source.learn(30)
    source.save(tmp_path / "one.zip")
    source_venv.save(tmp_path / "one.pkl")
    target_venv = VecNormalize(DummyVecEnv([lambda: FetchShapedEnv(3)]), norm_reward=False, training=False)
    carry_normalization(VecNormalize.load(str(tmp_path / "one.pkl"), DummyVecEnv([lambda: FetchShapedEnv(1)])),
                        target_venv, "fetch_blocks")  # fmt: skip
    assert np.allclose(target_venv.obs_rms["desired_goal"].mean[6:9], source_venv.obs_rms["desired_goal"].mean[3:6])
    loaded = load_agent(algo, str(tmp_path / "one.zip"), target_venv)
    for (name, a), b in zip(source.policy.state_dict().items(), loaded.policy.state_dict().values()):
        assert th.equal(a, b), name
    action, _ = loaded.predict(target_venv.reset(), deterministic=True)
    assert action.shape == (1, 4)


def test_carry_agent_callback_starts_a_fresh_run_from_the_source(tmp_path):
    source, source_venv = entity_model(DDPG, 1)
    source.learn(30)
    source.save(tmp_path / "one.zip")
    source_venv.save(tmp_path / "one.pkl")
    target, target_venv = entity_model(DDPG, 2, seed=1)
    callback = CarryAgentCallback(str(tmp_path / "one.zip"), str(tmp_path / "one.pkl"), verbose=0)
    callback.init_callback(target)
    callback.on_training_start({}, {})
    assert all(th.equal(a, b) for a, b in zip(source.policy.parameters(), target.policy.parameters()))
    assert np.allclose(target_venv.obs_rms["observation"].mean[:3], source_venv.obs_rms["observation"].mean[:3])
    mlp = DDPG("MultiInputPolicy", DummyVecEnv([lambda: FetchShapedEnv(2)]), policy_kwargs={"net_arch": [16]})
    into_mlp = CarryAgentCallback(str(tmp_path / "one.zip"), verbose=0)
    into_mlp.init_callback(mlp)
    with pytest.raises(ValueError, match="does not load into this policy unchanged"):
        into_mlp.on_training_start({}, {})
    with pytest.raises(FileNotFoundError, match="does not exist"):
        CarryAgentCallback(str(tmp_path / "missing.zip"))


class FakeEvaluations(BaseCallback):
    """Logs an eval/success_rate and dumps, as EvalCallback does, every 10 steps."""

    def __init__(self, rates):
        super().__init__()
        self.rates = list(rates)

    def _on_step(self):
        if self.n_calls % 10 == 0 and self.rates:
            self.logger.record("eval/success_rate", self.rates.pop(0))
            self.logger.dump(self.num_timesteps)
        return True


def test_stop_on_success_ends_a_stage_at_the_threshold(tmp_path):
    model, _ = entity_model(DDPG, 1)
    stop = StopOnSuccessCallback(threshold=0.9, evaluations=2, record_path=str(tmp_path / "stopped.json"), verbose=0)
    model.learn(200, callback=[stop, FakeEvaluations([0.5, 1.0, 0.7, 0.95, 0.9, 1.0])])
    assert stop.stopped_at == model.num_timesteps == 51  # the step after the 5th evaluation (0.95, 0.9)
    assert json.loads((tmp_path / "stopped.json").read_text()) == {
        "stopped_at": stop.stopped_at,
        "evaluations": [0.95, 0.9],
    }
    with pytest.raises(ValueError, match="threshold"):
        StopOnSuccessCallback(threshold=0)


def test_the_tool_use_spec_fits_the_tool_use_env():
    import gymnasium as gym

    import sb3_plan  # noqa: F401  (registers the env)

    env = gym.make("sb3_plan/FetchToolUse-v0")
    layout = EntitySpec.from_kwargs("fetch_tool_use").resolve(env.observation_space)
    obs, _ = env.reset(seed=0)
    rake, block = layout.names.index("rake"), layout.names.index("object0")
    assert np.allclose(obs["observation"][layout.observation[rake][:3]], obs["achieved_goal"][3:6])  # the tip
    assert np.allclose(obs["observation"][layout.observation[block][:3]], obs["achieved_goal"][layout.goal[block]])
    env.close()


def test_the_grasp_spec_gives_the_robot_the_finger_slot_of_the_grasp_domain():
    import gymnasium as gym

    import sb3_plan  # noqa: F401  (registers the env)
    from sb3_plan.wrappers import PlannerSubgoalWrapper

    env = PlannerSubgoalWrapper(gym.make("sb3_plan/FetchToolUse-v0"), domain_kwargs={"grasp": True})
    layout = EntitySpec.from_kwargs("fetch_tool_use_grasp").resolve(env.observation_space)
    obs, _ = env.reset(seed=0)
    robot = obs["achieved_goal"][layout.goal[0]]
    assert np.allclose(robot, np.r_[obs["observation"][:3], obs["observation"][12:14].sum()])  # gripper, opening
    assert np.allclose(obs["achieved_goal"][layout.goal[2]], obs["observation"][6:9])  # the block
    with pytest.raises(ValueError, match="goal slots"):
        EntitySpec.from_kwargs("fetch_tool_use").resolve(env.observation_space)  # the spec without the slot
    env.close()


def _planned_stack(n):
    import gymnasium as gym

    from sb3_plan.wrappers import PlannerSubgoalWrapper

    kwargs = {"n_blocks": n, "gripper_in_goal": True}
    return PlannerSubgoalWrapper(gym.make(f"sb3_plan/FetchStack{n}-v0"), "blocks", kwargs, reach_requires_atoms=True)


def _one_block_episode(mixture, twin, steps=50, seed=0):
    """The mixture's padded observations and the one-block env's own, side by side, for random actions."""
    padded, own = [mixture.reset(seed=seed)[0]], [twin.reset(seed=seed)[0]]
    for action in np.random.default_rng(seed).uniform(-1, 1, (steps, 4)).astype(np.float32):
        padded.append(mixture.step(action)[0])
        own.append(twin.step(action)[0])
    return padded, own


def test_the_mixture_repeats_the_last_object_for_absent_ones_and_masks_them():
    from sb3_plan.entities import OBJECT_MASK

    mixture = ObjectCountMixture([_planned_stack(1), _planned_stack(3)], weights=[1.0, 0.0])
    assert set(mixture.observation_space.spaces) == {"observation", "achieved_goal", "desired_goal", OBJECT_MASK}
    assert mixture.observation_space[OBJECT_MASK].shape == (3,)
    _, info = mixture.reset(seed=0)
    padded = mixture.step(np.zeros(4, dtype=np.float32))[0]
    twin = _planned_stack(1)  # the mixture seeds its first env with the seed itself
    twin.reset(seed=0)
    own = twin.step(np.zeros(4, dtype=np.float32))[0]
    assert info["n_objects"] == 1 and padded[OBJECT_MASK].tolist() == [1.0, 0.0, 0.0]
    one, three = (FETCH_BLOCKS.resolve(env.observation_space) for env in mixture.envs)
    for key in ("observation", "achieved_goal", "desired_goal"):
        field = "observation" if key == "observation" else "goal"
        for name in one.names:  # the robot's and block 1's values where the three-block layout has them
            source, target = (getattr(lay, field)[lay.names.index(name)] for lay in (one, three))
            assert np.array_equal(padded[key][target], own[key][source]), (key, name)
        block = getattr(one, field)[one.names.index("object0")]
        for name in ("object1", "object2"):  # the absent blocks repeat block 1
            assert np.array_equal(padded[key][getattr(three, field)[three.names.index(name)]], own[key][block])


def test_padded_goals_are_rewarded_as_the_one_block_planner_rewards_them_under_her_relabelling():
    mixture = ObjectCountMixture([_planned_stack(1), _planned_stack(2)], weights=[1.0, 0.0])
    twin = _planned_stack(1)
    padded, own = _one_block_episode(mixture, twin)
    rng = np.random.default_rng(1)
    t = rng.integers(0, len(own) - 1, 200)
    future = np.minimum(t + rng.integers(0, 10, 200), len(own) - 1)  # HER's "future" goals, and the real ones
    for goals in (padded, own):
        goals.append({"desired": np.stack([goals[i]["achieved_goal"] for i in future])})
    achieved = lambda goals: np.stack([goals[i]["achieved_goal"] for i in t + 1])  # noqa: E731
    real = lambda goals: np.stack([goals[i]["desired_goal"] for i in t])  # noqa: E731
    for desired in (lambda g: g[-1]["desired"], real):
        ours = mixture.compute_reward(achieved(padded), desired(padded))
        theirs = twin.compute_reward(achieved(own), desired(own))
        assert np.array_equal(ours, theirs)
    assert 0 < (mixture.compute_reward(achieved(padded), padded[-1]["desired"]) == 0).sum() < 200


@pytest.mark.parametrize("attention_layers", [0, 1])
def test_masked_objects_leave_the_features_as_the_one_block_env_gives_them(attention_layers):
    mixture = ObjectCountMixture([_planned_stack(1), _planned_stack(3)], weights=[1.0, 0.0])
    twin = _planned_stack(1)
    padded, own = _one_block_episode(mixture, twin, steps=5)
    as_batch = lambda obs: {k: th.as_tensor(np.stack([o[k] for o in obs]), dtype=th.float32) for k in obs[0]}  # noqa: E731
    kwargs = dict(attention_layers=attention_layers, token_layers=(32,), embed_dim=16, robot_context=True)
    th.manual_seed(0)
    on_one = EntityExtractor(twin.observation_space, **kwargs)
    on_mixture = EntityExtractor(mixture.observation_space, **kwargs)
    on_mixture.load_state_dict(on_one.state_dict())
    expected = on_one(as_batch(own))
    th.testing.assert_close(on_mixture(as_batch(padded)), expected)
    unmasked = {k: v for k, v in as_batch(padded).items() if k != "object_mask"}  # the repeats counted as blocks
    on_unmasked = EntityExtractor(spaces.Dict({k: mixture.observation_space[k] for k in unmasked}), **kwargs)
    on_unmasked.load_state_dict(on_one.state_dict())
    assert not th.allclose(on_unmasked(unmasked), expected)


def test_a_mask_of_the_wrong_size_and_a_normalised_mask_are_named():
    from sb3_plan.entities import check_spec

    space = spaces.Dict({**fetch_space(2).spaces, "object_mask": spaces.Box(0, 1, (3,))})
    with pytest.raises(ValueError, match="object_mask.*one value per object, \\(2,\\)"):
        check_spec(FETCH_BLOCKS, space)
    mixture = ObjectCountMixture([_planned_stack(1), _planned_stack(2)])
    source = VecNormalize(DummyVecEnv([lambda: _planned_stack(1)]))
    with pytest.raises(ValueError, match="norm_obs_keys"):
        carry_normalization(source, VecNormalize(DummyVecEnv([lambda: mixture])), "fetch_blocks")
    keys = ["observation", "achieved_goal", "desired_goal"]
    carry_normalization(source, VecNormalize(DummyVecEnv([lambda: mixture]), norm_obs_keys=keys), "fetch_blocks")


def test_the_registered_mixture_trains_an_entity_agent_with_her_on_both_counts():
    import gymnasium as gym
    from stable_baselines3 import HerReplayBuffer

    env = gym.make("sb3_plan/FetchStackMix-v0", counts=(1, 2))
    policy_kwargs = {"net_arch": [16], "features_extractor_class": EntityExtractor}
    model = DDPG("MultiInputPolicy", env, replay_buffer_class=HerReplayBuffer, policy_kwargs=policy_kwargs,
                 learning_starts=100, train_freq=(1, "episode"), gradient_steps=2, seed=0)  # fmt: skip
    model.learn(400)
    stored = model.replay_buffer.observations["object_mask"][: model.replay_buffer.pos, 0]
    one_block_steps = stored[:, 1] == 0.0  # block 2 absent
    assert 0 < one_block_steps.sum() < len(stored) and (stored[:, 0] == 1.0).all()


def test_a_mixture_gives_each_count_its_own_env_arguments_and_names_a_stray_count():
    import gymnasium as gym

    env = gym.make("sb3_plan/FetchStackMix2-v0", count_env_kwargs={1: {"air_target_prob": 1.0}})
    one, two = (wrapped.unwrapped for wrapped in env.unwrapped.envs)
    assert (one.air_target_prob, two.air_target_prob) == (1.0, 0.0)
    two_blocks = env.unwrapped.envs[1].observation_space
    assert all(env.observation_space[key] == space for key, space in two_blocks.items())  # the two-block layout
    with pytest.raises(ValueError, match=r"counts \[3\] that are not among counts \(1, 2\)"):
        gym.make("sb3_plan/FetchStackMix2-v0", count_env_kwargs={3: {}})


def test_a_noisy_mixture_puts_the_noise_before_each_planner_and_keeps_success_noise_free():
    import gymnasium as gym

    from sb3_plan.wrappers import ObservationNoiseWrapper

    clean, noisy = gym.make("sb3_plan/FetchStackMix2-v0"), gym.make("sb3_plan/FetchStackMix2-v0", kappa=0.5)
    for planner in noisy.unwrapped.envs:
        assert isinstance(planner.env, ObservationNoiseWrapper) and planner.env.kappa == 0.5
        planner.env.refresh = 1  # the noise starts at the first refresh
    assert not any(isinstance(planner.env, ObservationNoiseWrapper) for planner in clean.unwrapped.envs)
    for env in (clean, noisy):
        env.reset(seed=3)
    action = np.zeros(4)
    for _ in range(3):
        (a, *_, info_a), (b, *_, info_b) = clean.step(action), noisy.step(action)
    assert not np.allclose(a["achieved_goal"], b["achieved_goal"])
    assert info_a["is_success"] == info_b["is_success"]
    with pytest.raises(ValueError, match="kappa must be >= 0"):
        gym.make("sb3_plan/FetchStackMix2-v0", kappa=-0.1)


def test_a_mixture_gives_every_count_the_domain_arguments_and_the_planner_its_own():
    import gymnasium as gym

    env = gym.make("sb3_plan/FetchStackMix2-v0", domain_kwargs={"lift": 0.1}, settle_steps=2)
    for planner, n in zip(env.unwrapped.envs, (1, 2)):
        assert planner.replan.settle == 2
        planner.reset(seed=0)
        assert planner.plan_length == 3 * n + 1  # each block: to it, place it, lift from it; then the goal
