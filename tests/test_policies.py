"""TargetBoundedMultiInputPolicy: the target critic is clamped, the online one is not, the actor's
objective carries the action penalty, exploring actions are partly uniform, and all of it survives
save/load."""

import pytest
import torch as th
from stable_baselines3 import DDPG, HerReplayBuffer

from sb3_plan.policies import TargetBoundedMultiInputPolicy

from conftest import make_pick_and_place


def _model(learning_rate=1e-3, **policy_kwargs):
    kwargs = dict(net_arch=[16, 16], **policy_kwargs)
    return DDPG(
        TargetBoundedMultiInputPolicy,
        make_pick_and_place(),
        replay_buffer_class=HerReplayBuffer,
        policy_kwargs=kwargs,
        learning_starts=100,
        learning_rate=learning_rate,
        seed=0,
    )


def _observations_and_actions(model, n):
    obs = {key: th.as_tensor(space.sample()[None].repeat(n, 0)) for key, space in model.observation_space.items()}
    return obs, th.rand(n, model.action_space.shape[0]) * 2 - 1


def _q_values(critic, model, n=32):
    return critic(*_observations_and_actions(model, n))[0]


def _shift_output(critic, bias):
    with th.no_grad():
        critic.q_networks[0][-1].bias.fill_(bias)


def test_target_critic_is_clamped_and_the_online_critic_is_not():
    model = _model(target_q_bounds=(-50, 0))
    for bias, bound in ((1e3, 0.0), (-1e3, -50.0)):
        _shift_output(model.critic, bias)
        model.critic_target.load_state_dict(model.critic.state_dict())
        assert th.all(_q_values(model.critic_target, model) == bound)
        assert th.all(th.abs(_q_values(model.critic, model)) > 100)


def test_without_bounds_the_policy_is_sb3s():
    model = _model()
    _shift_output(model.critic_target, 1e3)
    assert th.all(_q_values(model.critic_target, model) > 100)


def test_bounds_and_penalty_survive_save_load_and_training(tmp_path):
    model = _model(target_q_bounds=(-50, 0), action_l2=0.5, random_action_prob=0.3)
    model.learn(200)
    model.save(tmp_path / "model")
    loaded = DDPG.load(tmp_path / "model", env=make_pick_and_place())
    assert isinstance(loaded.policy, TargetBoundedMultiInputPolicy)
    assert loaded.critic.action_l2 == 0.5
    assert loaded.critic_target.q_bounds == (-50.0, 0.0)
    assert loaded.critic.q_bounds is None
    assert loaded.policy.random_action_prob == 0.3


def test_the_actors_objective_is_q_less_the_action_penalty():
    model = _model(action_l2=2.0)
    obs, actions = _observations_and_actions(model, 8)
    penalty = 2.0 * actions.pow(2).mean(dim=1, keepdim=True)
    th.testing.assert_close(model.critic.q1_forward(obs, actions), model.critic(obs, actions)[0] - penalty)
    assert model.critic_target.action_l2 == 0.0


def test_a_strong_action_penalty_pulls_the_actions_in():
    sizes = {}
    for action_l2 in (0.0, 100.0):
        model = _model(learning_rate=1e-2, action_l2=action_l2)
        with th.no_grad():  # start near the bound (tanh 0.9), where the penalty still has a gradient
            model.actor.mu[-2].bias.fill_(1.5)
        model.actor_target.load_state_dict(model.actor.state_dict())
        model.learn(600)
        obs = model.replay_buffer.sample(256, env=None).observations  # states the actor was trained on
        with th.no_grad():
            sizes[action_l2] = model.actor(obs).abs().mean().item()
    assert sizes[100.0] < 0.5 * sizes[0.0]


@pytest.mark.parametrize("bounds", [(0, -50), (1, 1)])
def test_empty_bounds_are_refused(bounds):
    with pytest.raises(ValueError, match="low < high"):
        _model(target_q_bounds=bounds)


def test_a_negative_action_penalty_is_refused():
    with pytest.raises(ValueError, match="action_l2 must be >= 0"):
        _model(action_l2=-1.0)


def _exploring_actions(model, n=2000):
    obs = {key: space.sample()[None].repeat(n, 0) for key, space in model.observation_space.items()}
    deterministic = model.policy.scale_action(model.predict(obs, deterministic=True)[0])
    exploring = model.policy.scale_action(model.predict(obs, deterministic=False)[0])
    return deterministic, exploring


def test_a_share_of_exploring_actions_is_uniform_and_evaluation_is_untouched():
    model = _model(random_action_prob=0.3)
    deterministic, exploring = _exploring_actions(model)
    replaced = (exploring != deterministic).any(axis=1)
    assert 0.25 < replaced.mean() < 0.35
    drawn = exploring[replaced]
    assert drawn.min() >= -1 and drawn.max() <= 1 and abs(drawn.mean()) < 0.05 and 0.5 < drawn.std() / 0.577 < 1.1
    assert (exploring[~replaced] == deterministic[~replaced]).all()


def test_without_random_actions_exploring_equals_deterministic():
    deterministic, exploring = _exploring_actions(_model())
    assert (exploring == deterministic).all()


@pytest.mark.parametrize("share", [-0.1, 1.5])
def test_a_share_of_random_actions_outside_0_1_is_refused(share):
    with pytest.raises(ValueError, match="random_action_prob must be in"):
        _model(random_action_prob=share)
