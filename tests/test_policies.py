"""TargetBoundedMultiInputPolicy: the target critic is clamped, the online one is not, and both survive save/load."""

import pytest
import torch as th
from stable_baselines3 import DDPG, HerReplayBuffer

from sb3_plan.policies import TargetBoundedMultiInputPolicy

from conftest import make_pick_and_place


def _model(**policy_kwargs):
    kwargs = dict(net_arch=[16, 16], **policy_kwargs)
    return DDPG(
        TargetBoundedMultiInputPolicy,
        make_pick_and_place(),
        replay_buffer_class=HerReplayBuffer,
        policy_kwargs=kwargs,
        learning_starts=100,
        seed=0,
    )


def _q_values(critic, model, n=32):
    obs = {key: th.as_tensor(space.sample()[None].repeat(n, 0)) for key, space in model.observation_space.items()}
    actions = th.rand(n, model.action_space.shape[0]) * 2 - 1
    return critic(obs, actions)[0]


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


def test_bounds_survive_save_load_and_training(tmp_path):
    model = _model(target_q_bounds=(-50, 0))
    model.learn(200)
    model.save(tmp_path / "model")
    loaded = DDPG.load(tmp_path / "model", env=make_pick_and_place())
    assert isinstance(loaded.policy, TargetBoundedMultiInputPolicy)
    assert loaded.critic_target.q_bounds == (-50.0, 0.0)
    assert loaded.critic.q_bounds is None


@pytest.mark.parametrize("bounds", [(0, -50), (1, 1)])
def test_empty_bounds_are_refused(bounds):
    with pytest.raises(ValueError, match="low < high"):
        _model(target_q_bounds=bounds)
