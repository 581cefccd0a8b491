"""The rl-zoo3 config files come from sb3_plan.zoo, whose task table matches the envs."""

import runpy
from pathlib import Path

import gymnasium as gym
import pytest
import torch as th

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan import zoo
from sb3_plan.domains import ENV_DOMAINS
from sb3_plan.wrappers import PlannerSubgoalWrapper

CONFIGS = Path(__file__).parents[1] / "zoo_configs"


@pytest.mark.parametrize("env_id", sorted(zoo.TASKS))
def test_the_task_table_holds_each_envs_horizon_and_observation_size(env_id):
    env = gym.make(env_id)
    task = zoo.TASKS[env_id]
    assert (env.spec.max_episode_steps, env.observation_space["observation"].shape[0]) == task[:2]
    assert env_id in ENV_DOMAINS  # the planner finds its domain from the env's id
    env.close()


@pytest.mark.parametrize(("name", "algo", "planned"), [("ddpg", "ddpg", True), ("ddpg_plain_her", "ddpg", False),
                                                       ("td3", "td3", True), ("sac", "sac", True),
                                                       ("tqc", "tqc", True)])  # fmt: skip
def test_each_config_file_is_the_generated_entries(name, algo, planned):
    """rl-zoo3 runs a .py config with exec and reads its ``hyperparams``; the file is the generator's."""
    assert runpy.run_path(str(CONFIGS / f"{name}.py"))["hyperparams"] == zoo.hyperparams(algo, planned)


def test_the_plain_twin_is_the_planned_entry_without_the_planner():
    for env_id in zoo.TASKS:
        planned, plain = zoo.hyperparams("ddpg")[env_id], zoo.hyperparams("ddpg", planned=False)[env_id]
        assert [next(iter(w)) for w in planned["env_wrapper"]][-1] == zoo.PLANNER
        assert plain["env_wrapper"] == planned["env_wrapper"][:-1]
        assert {k for k in planned.keys() | plain.keys() if planned.get(k) != plain.get(k)} == {
            "env_wrapper",
            "callback",
        }


def test_sac_acts_with_an_averaged_actor_planned_and_plain():
    for planned in (True, False):
        for env_id, entry in zoo.hyperparams("sac", planned).items():
            assert zoo.AVERAGED_ACTOR in entry["callback"], env_id
    assert all("callback" not in entry for entry in zoo.hyperparams("ddpg", planned=False).values())


def test_the_paper_settings_for_a_long_task():
    entry = zoo.hyperparams("ddpg")["sb3_plan/AntFourRooms-v0"]
    assert entry["gamma"] == 0.99857 and entry["gradient_steps"] == 210 and entry["buffer_size"] == 1_000_000
    assert eval(entry["policy_kwargs"]) == {"net_arch": [324, 324, 324], "target_q_bounds": (-700, 0)}
    point = zoo.hyperparams("ddpg")["sb3_plan/PointFourRooms-v0"]  # discounted as a 50-step task
    assert point["gamma"] == 0.98 and eval(point["policy_kwargs"])["target_q_bounds"] == (-50, 0)
    with pytest.raises(ValueError, match="no zoo entries for 'ppo'"):
        zoo.hyperparams("ppo")


def test_the_planner_of_an_entry_takes_the_envs_domain_and_its_reach_test():
    (kwargs,) = [
        w[zoo.PLANNER] for w in zoo.hyperparams("ddpg")["sb3_plan/FetchStack2-v0"]["env_wrapper"] if zoo.PLANNER in w
    ]
    env = PlannerSubgoalWrapper(gym.make("sb3_plan/FetchStack2-v0"), **kwargs)
    assert env.domain.layout.names == ("gripper", "o1", "o2") and env.reach_requires_atoms


def test_a_mixture_plans_inside_and_trains_every_50_steps():
    entry = zoo.hyperparams("ddpg")["sb3_plan/FetchStackMix-v0"]
    assert entry["env_wrapper"] == [{zoo.OBJECT_MASK: zoo.LIFT_COLUMN}] and entry["train_freq"] == [50, "step"]
    assert entry["gradient_steps"] == 15 and entry["buffer_size"] == 750_000  # FetchStack3's, per 50 steps
    assert "sb3_plan/FetchStackMix-v0" not in zoo.hyperparams("ddpg", planned=False)  # it cannot plan less
    two = zoo.hyperparams("ddpg")["sb3_plan/FetchStackMix2-v0"]  # one and two blocks: FetchStack2's settings
    assert two["gradient_steps"] == 15 and two["buffer_size"] == 500_000


@pytest.mark.parametrize("algo", zoo.ALGOS)
def test_a_mixture_is_object_centric_and_discounts_as_a_50_step_task(algo):
    entry = zoo.hyperparams(algo)["sb3_plan/FetchStackMix-v0"]
    assert entry["gamma"] == 0.98 and entry["replay_buffer_class"] == zoo.SUBGOAL_HER
    kwargs = entry["policy_kwargs"]
    assert f"features_extractor_kwargs={zoo.RELATIONAL}" in kwargs and "net_arch=[256, 256]" in kwargs
    assert ("target_q_bounds=(-50, 0)" in kwargs and "action_l2=1.0" in kwargs) == (algo in ("ddpg", "td3"))
    assert entry["env_kwargs"] == {
        "count_env_kwargs": {1: zoo.TRAINING_ENV_KWARGS["sb3_plan/FetchStack1-v0"]},
        "settle_steps": 2,
        "settle_actions": "move_o",
        "domain_kwargs": {"lift": 0.1, "hover": 0.12},
    }


def test_object_centric_keeps_the_clamp_and_leaves_an_object_centric_entry_as_it_is():
    mlp = "dict(net_arch=[480, 480, 480], target_q_bounds=(-50, 0))"
    kwargs = zoo.object_centric(mlp, extractor_kwargs=zoo.RELATIONAL)
    assert eval(kwargs.replace(zoo.EXTRACTOR, "'extractor'")) == {
        "net_arch": [256, 256], "target_q_bounds": (-50, 0), "features_extractor_class": "extractor",
        "features_extractor_kwargs": {"token_layers": (256,), "embed_dim": 128, "robot_context": True},
    }  # fmt: skip
    assert zoo.object_centric(kwargs) == kwargs


def test_object_centric_gives_a_task_its_entity_spec_and_the_extractor_fits_the_tool_use_env():
    from sb3_plan.extractors import EntityExtractor

    task = "sb3_plan/FetchToolUse-v0"
    mlp = zoo.hyperparams("ddpg")[task]["policy_kwargs"]
    relational = zoo.object_centric(mlp, extractor_kwargs=zoo.RELATIONAL, task=task)
    kwargs = eval(relational.replace(zoo.EXTRACTOR, "None"))
    assert kwargs["features_extractor_kwargs"] == {**eval(zoo.RELATIONAL), "entities": "fetch_tool_use"}
    plain = eval(zoo.object_centric(mlp, task=task).replace(zoo.EXTRACTOR, "None"))
    assert plain["features_extractor_kwargs"] == {"entities": "fetch_tool_use"}
    assert "features_extractor_kwargs" not in zoo.object_centric(mlp, task="sb3_plan/FetchStack2-v0")
    env = PlannerSubgoalWrapper(gym.make("sb3_plan/FetchToolUse-v0"), "tool_use")
    extractor = EntityExtractor(env.observation_space, **kwargs["features_extractor_kwargs"])
    obs, _ = env.reset(seed=0)
    features = extractor({key: th.as_tensor(value, dtype=th.float32)[None] for key, value in obs.items()})
    assert features.shape == (1, extractor.features_dim) and th.isfinite(features).all()
    env.close()


def test_rl_zoo3_builds_the_mixtures_learner_from_the_config_file(tmp_path):
    """The entry as rl-zoo3 reads it: masked subgoal objects, lifted one-block episodes in training,
    the relational extractor in actor and critic, SubgoalHerReplayBuffer."""
    import argparse

    from rl_zoo3.exp_manager import ExperimentManager

    from sb3_plan.extractors import EntityExtractor
    from sb3_plan.replay import SubgoalHerReplayBuffer
    from sb3_plan.wrappers import SubgoalObjectMask

    manager = ExperimentManager(argparse.Namespace(), "ddpg", "sb3_plan/FetchStackMix2-v0", str(tmp_path),
                                config=str(CONFIGS / "ddpg.py"), n_timesteps=100, eval_freq=-1)  # fmt: skip
    model = manager.setup_experiment()[0]
    venv = model.get_env()
    assert venv.env_is_wrapped(SubgoalObjectMask) == [True]
    assert venv.get_attr("column") == [0.12] and venv.get_attr("column_from") == [0.085]
    (mixture,) = venv.get_attr("envs")
    assert [env.unwrapped.air_target_prob for env in mixture] == [0.5, 0.0]  # lifted targets for one block only
    assert [env.replan.settle for env in mixture] == [2, 2]  # each count's planner: settling and the lift
    assert all("(gripper_over o1)" in env.domain.by_atom for env in mixture)
    assert "(above o2 o1)" in mixture[1].domain.by_atom  # two blocks: the second goes over the first, then down
    assert isinstance(model.actor.features_extractor, EntityExtractor)
    assert isinstance(model.critic.features_extractor, EntityExtractor)
    assert isinstance(model.replay_buffer, SubgoalHerReplayBuffer) and model.gamma == 0.98


def test_a_mixtures_normalisation_leaves_its_object_mask_as_it_is():
    import ast

    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    normalize = ast.literal_eval(zoo.hyperparams("ddpg")["sb3_plan/FetchStackMix2-v0"]["normalize"])
    venv = VecNormalize(DummyVecEnv([lambda: gym.make("sb3_plan/FetchStackMix2-v0")]), **normalize)
    masks = [venv.reset()["object_mask"][0].tolist()]
    for _ in range(3):
        venv.seed(len(masks))
        masks.append(venv.reset()["object_mask"][0].tolist())
    assert {tuple(mask) for mask in masks} <= {(1.0, 0.0), (1.0, 1.0)}


def test_the_target_clamp_is_the_returns_range_of_the_discount():
    for env_id, task in zoo.TASKS.items():
        entry = zoo.hyperparams("ddpg")[env_id]
        low = float(entry["policy_kwargs"].split("target_q_bounds=(")[1].split(",")[0])
        assert low == pytest.approx(-1 / (1 - entry["gamma"]), rel=2e-3), env_id


def test_fetchstack1_trains_on_lifted_targets_and_evaluates_on_its_own(tmp_path):
    """rl-zoo3 gives an entry's env_kwargs to the training env only; its evaluation env keeps the defaults."""
    import argparse

    from rl_zoo3.exp_manager import ExperimentManager

    manager = ExperimentManager(argparse.Namespace(), "ddpg", "sb3_plan/FetchStack1-v0", str(tmp_path),
                                config=str(CONFIGS / "ddpg.py"), n_timesteps=100)  # fmt: skip
    manager._preprocess_hyperparams(manager.read_hyperparameters()[0])
    training, evaluation = manager.create_envs(1, no_log=True), manager.create_envs(1, eval_env=True, no_log=True)
    assert training.get_attr("air_target_prob") == [0.5] and training.get_attr("target_min_distance") == [0.0]
    assert evaluation.get_attr("air_target_prob") == [0.0] and evaluation.get_attr("target_min_distance") == [0.1]
