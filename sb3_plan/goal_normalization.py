"""One running mean and variance for a goal env's achieved and desired goals in VecNormalize.

Behind :class:`~sb3_plan.wrappers.PlannerSubgoalWrapper` the desired goal is the plan's subgoal,
and a subgoal slot can be nearly constant: FetchToolUse's gripper subgoal is the rake's grasp
point, always at the handle's height. VecNormalize learns each key's statistics from the
observations the env returns, so the desired goal's height gets a standard deviation of 1e-4 m.
HER then relabels desired goals with achieved ones (a gripper 10 cm over the table), which lie
a thousand standard deviations out and are clipped to ``clip_obs``: the networks cannot tell the
relabelled goals apart, and HER teaches nothing about that slot (docs/results.md, session 22).
The HER authors normalise every goal with one normaliser fed with the goals the networks train
on. :func:`share_goal_statistics` makes VecNormalize do the same: both goal keys use one
``RunningMeanStd``, updated with the achieved and the desired goals of every step.

With rl-zoo3, add the callback: ``callback: [sb3_plan.goal_normalization.SharedGoalStatistics]``.
The sharing is kept in VecNormalize's pickle, and SB3's EvalCallback copies it to the evaluation env.
"""

from __future__ import annotations

from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecNormalize, unwrap_vec_normalize

GOAL_KEYS = ("achieved_goal", "desired_goal")


def share_goal_statistics(venv: VecNormalize) -> None:
    """Make ``venv`` normalise its desired goals with the statistics of its achieved goals, one
    ``RunningMeanStd`` that both keys update from now on (the achieved goals' so far are kept)."""
    rms = venv.obs_rms if isinstance(venv.obs_rms, dict) else {}
    missing = [key for key in GOAL_KEYS if key not in rms]
    if missing:
        raise ValueError(
            f"VecNormalize does not normalise {missing}: sharing goal statistics needs a goal env's Dict "
            f"observation with both goal keys in norm_obs_keys (normalised keys: {sorted(rms)})"
        )
    achieved, desired = rms["achieved_goal"], rms["desired_goal"]
    if achieved.mean.shape != desired.mean.shape:
        raise ValueError(
            f"achieved goals of shape {achieved.mean.shape} and desired goals of shape {desired.mean.shape} "
            "cannot share statistics: they need the same layout"
        )
    rms["desired_goal"] = achieved


class SharedGoalStatistics(BaseCallback):
    """Share the training env's goal statistics (:func:`share_goal_statistics`) when training starts."""

    def _on_training_start(self) -> None:
        venv = unwrap_vec_normalize(self.training_env)
        if venv is None:
            raise ValueError(
                "SharedGoalStatistics needs a VecNormalize training env (rl-zoo3: normalize: true, "
                "or wrap the env in stable_baselines3's VecNormalize)"
            )
        share_goal_statistics(venv)

    def _on_step(self) -> bool:
        return True
