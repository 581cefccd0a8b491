"""HER relabelling limited to the near future: goals reached within ``future_window`` steps.

With ``goal_selection_strategy="future"``, SB3's HerReplayBuffer relabels a transition with an
achieved goal drawn from anywhere later in its episode. In a long episode discounted as a short
task (the point's rooms: 700 steps, gamma 0.98) most of those goals lie further ahead than the
discount reaches, where every return is the clamp's -1/(1 - gamma). ``future_window`` draws them
from the next ``future_window`` transitions instead (the current one included, as SB3 does).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3 import HerReplayBuffer
from stable_baselines3.her.goal_selection_strategy import GoalSelectionStrategy


class WindowedHerReplayBuffer(HerReplayBuffer):
    """SB3's HerReplayBuffer whose "future" goals come from the next ``future_window`` transitions."""

    def __init__(self, *args: Any, future_window: int, **kwargs: Any):
        super().__init__(*args, **kwargs)
        if self.goal_selection_strategy != GoalSelectionStrategy.FUTURE:
            raise ValueError(
                f"future_window limits the 'future' strategy; got {self.goal_selection_strategy.name.lower()!r}"
            )
        if not (isinstance(future_window, int) and future_window >= 1):
            raise ValueError(f"future_window must be a whole number of steps >= 1, got {future_window!r}")
        self.future_window = future_window

    def _sample_goals(self, batch_indices: np.ndarray, env_indices: np.ndarray) -> np.ndarray:
        batch_ep_start = self.ep_start[batch_indices, env_indices]
        batch_ep_length = self.ep_length[batch_indices, env_indices]
        current = (batch_indices - batch_ep_start) % self.buffer_size
        chosen = np.random.randint(current, np.minimum(current + self.future_window, batch_ep_length))
        return self.next_observations["achieved_goal"][(chosen + batch_ep_start) % self.buffer_size, env_indices]
