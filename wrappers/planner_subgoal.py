"""PlannerSubgoalWrapper: a goal env whose desired goal is the planner's next subgoal."""

from __future__ import annotations

import time
import warnings
from typing import Any, Literal

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from sb3_plan.domain import PlanningDomain
from sb3_plan.grounding import ground_subgoal
from sb3_plan.planning import CachedPlanner, NoPlanError, Plan, SearchLimitReached
from sb3_plan.planning.pyperplan_planner import SearchName
from sb3_plan.slots import OBS_KEYS


class PlannerSubgoalWrapper(gym.Wrapper):
    """Turn a goal-conditioned env into a subgoal-conditioned one: abstract, plan, ground, swap the goal.

    Example::

        >>> import gymnasium as gym, gymnasium_robotics
        >>> from sb3_plan.domains import blocks
        >>> from sb3_plan.wrappers import PlannerSubgoalWrapper
        >>> gym.register_envs(gymnasium_robotics)
        >>> env = PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"), blocks.domain(n_blocks=1))
        >>> obs, info = env.reset(seed=0)
        >>> obs["desired_goal"].shape, info["plan_length"]
        ((6,), 2)

    Observation: ``observation`` is the env's own; ``achieved_goal`` is the slot vector (k = 3 per
    slot); ``desired_goal`` is the grounded subgoal. The reward is the sparse reward of
    :meth:`compute_reward` on the returned ``achieved_goal`` / ``desired_goal`` (0 when every slot
    is within its threshold, and with ``reach_requires_atoms`` the goal's atoms hold; else -1), so
    HER relabelling and SB3's ``check_env`` agree with it.

    When the subgoal is recomputed: at ``reset``, and after a ``step`` whose abstract state S
    differs from the S of the last plan, provided that (``replan="monitor"``, the default) the
    plan's first action is over: its effects G_sub hold, its continuous subgoal is reached, or an
    atom it should keep (true then and in G_sub) was lost; or the env's goal changed; or the
    subgoal is the final goal. ``replan="on_change"`` recomputes on every change of S. Then the
    (cached) planner is asked for a plan from S to G and G_sub is grounded from the current
    achieved goal (Algorithm 1). Between two recomputations the subgoal stays fixed (with
    ``reground_reached``, a subgoal reached while S did not change is grounded again). With no plan
    (unsolvable, search limit) or an empty one (G already holds) the subgoal is the final goal;
    ``info`` counts these cases.

    The switch step: the transition on which the subgoal changes carries the old subgoal in
    ``obs`` and the new one in ``next_obs``, with the reward of the new one. SB3 stores it as is
    (the default). :class:`sb3_plan.her.SingleSubgoalHerReplayBuffer` instead stores it against
    the old subgoal, for measuring the difference.

    Args:
        env: a goal env with a Dict observation holding ``observation``, ``achieved_goal`` and
            ``desired_goal``.
        domain: a :class:`~sb3_plan.PlanningDomain`, or the name of one in
            :mod:`sb3_plan.domains` (built with ``domain_kwargs``), so a YAML file can name it; None
            (the default) takes the domain registered for the env's id (``sb3_plan.domains.ENV_DOMAINS``).
        search, max_nodes, time_limit: the planner's search (see
            :class:`~sb3_plan.planning.PyperplanPlanner`).
        on_no_plan: ``"final_goal"`` (fall back to the final goal and count it; warns once) or
            ``"raise"`` (:class:`~sb3_plan.NoPlanError`, also when the search hits its limits).
        replan: ``"monitor"`` or ``"on_change"``, see above. Under "on_change", walking away
            from a precondition (leaving a room's centre for its door) re-plans back to it.
        reground_reached: ground a subgoal again when it is reached while S did not change.
            Such a subgoal is stale (the block it was grounded on was pushed by less than its
            threshold) and pays 0 without the plan moving on. Off by default: on
            FetchPickAndPlace (two seeds) the agent learned far slower with it (docs/results.md).
        reach_requires_atoms: a (sub)goal counts as reached, in the reward and for re-planning,
            only while every atom that holds in it holds in the achieved state too; None (the
            default) takes the domain's choice (on for the blocks and tool-use domains). The goal stays
            still, and a stale subgoal (``gripper_at o1`` grounded where the block was before a
            push) no longer pays 0. A function of the two vectors, so HER relabels with it.
        replan_patience: a change of S that would re-plan (see above) does so only once it has
            lasted more than this many steps in a row; a reached subgoal or a new env goal still
            re-plans at once. For noisy observations, whose atoms flicker near their thresholds;
            0 (the default) re-plans on the first step.
        success_key: the env's ``info`` entry that says whether the final goal is reached;
            ``info["is_success"]`` is set from it. None reads ``is_success``, or ``success`` (as
            gymnasium-robotics' mazes report it); an env with neither is judged by the slots
            (every slot within its threshold of the final goal), with a warning once.
    """

    def __init__(
        self,
        env: gym.Env,
        domain: PlanningDomain | str | None = None,
        domain_kwargs: dict[str, Any] | None = None,
        search: SearchName = "bfs",
        max_nodes: int = 100_000,
        time_limit: float | None = None,
        on_no_plan: Literal["final_goal", "raise"] = "final_goal",
        replan: Literal["monitor", "on_change"] = "monitor",
        reground_reached: bool = False,
        reach_requires_atoms: bool | None = None,
        replan_patience: int = 0,
        success_key: str | None = None,
    ):
        super().__init__(env)
        _check_goal_env(env)
        if domain is None:
            domain = _registered_domain(env, domain_kwargs)
        elif not isinstance(domain, (PlanningDomain, str)):
            raise TypeError(
                f"domain must be a PlanningDomain, the name of one in sb3_plan.domains, or None (the env's "
                f"registered domain), got {domain!r}; e.g. sb3_plan.domains.blocks.domain(n_blocks=1)"
            )
        elif isinstance(domain, str):
            from sb3_plan.domains import make

            domain = make(domain, **(domain_kwargs or {}))
        elif domain_kwargs:
            raise ValueError("domain_kwargs are only used when domain is given by name or found from the env's id")
        if on_no_plan not in ("final_goal", "raise"):
            raise ValueError(f"on_no_plan must be 'final_goal' or 'raise', got {on_no_plan!r}")
        self.domain = domain
        self.layout = domain.layout
        self.layout.validate_against(env.observation_space)
        self.planner = CachedPlanner(domain.make_planner(search, max_nodes, time_limit))
        self.on_no_plan = on_no_plan
        if replan not in ("monitor", "on_change"):
            raise ValueError(f"replan must be 'monitor' or 'on_change', got {replan!r}")
        self.replan = replan
        self.reground_reached = reground_reached
        self.reach_requires_atoms = (
            domain.reach_requires_atoms if reach_requires_atoms is None else reach_requires_atoms
        )
        if (
            isinstance(replan_patience, bool)
            or not isinstance(replan_patience, (int, np.integer))
            or replan_patience < 0
        ):
            raise ValueError(f"replan_patience must be >= 0 and a whole number of steps, got {replan_patience!r}")
        self.replan_patience = replan_patience
        self.success_key = success_key
        self._warned_success = False
        self._unsettled_steps = 0
        goal_box = spaces.Box(-np.inf, np.inf, shape=(self.layout.dim,), dtype=np.float64)
        self.observation_space = spaces.Dict(
            {"observation": env.observation_space["observation"], "achieved_goal": goal_box, "desired_goal": goal_box}
        )
        self.no_plan_count = 0
        self.search_limit_count = 0
        self._warned_no_plan = False
        self._env_goal: bytes = b""
        self._reset_episode_stats()

    # The pipeline ------------------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        self._reset_episode_stats()
        achieved = self._read(obs)
        self._observed_state = self._abstract(obs, achieved)
        self._replan(obs, achieved, self._observed_state)
        return self._observation(obs, achieved), self._info(info, achieved, switched=None)

    def step(self, action):
        obs, _, terminated, truncated, info = self.env.step(action)
        self._planner_time = 0.0
        achieved = self._read(obs)
        reached = bool(self._reached(achieved, self._subgoal))
        if reached and self._pursuing_plan and not self._subgoal_counted:
            self.subgoals_reached += 1
            self._subgoal_counted = True
        state = self._observed_state = self._abstract(obs, achieved)
        switched = False
        if self._should_replan(state, reached, obs):
            previous = self._subgoal
            self._replan(obs, achieved, state)
            switched = not np.array_equal(previous, self._subgoal)
            if switched:
                reached = bool(self._reached(achieved, self._subgoal))
        new_obs = self._observation(obs, achieved)
        reward = 0.0 if reached else -1.0  # == compute_reward(achieved, desired_goal)
        return new_obs, reward, terminated, truncated, self._info(info, achieved, switched)

    def _should_replan(self, state: frozenset[str], reached: bool, obs: dict) -> bool:
        goal_changed = self._goal_changed(obs)
        if state == self._state and not goal_changed:
            self._unsettled_steps = 0
            # A subgoal reached while S stays put is stale: the objects it was grounded on moved
            # (a block pushed away), and the agent earns 0 by sitting on it.
            return self.reground_reached and reached and self._pursuing_plan
        if goal_changed or (reached and self._pursuing_plan):
            return True
        if self.replan == "monitor" and self._pursuing_plan:
            # The first action is under way until its effects hold, its continuous subgoal is
            # reached, or an atom it needs to keep (true at planning time and in G_sub) is lost.
            # Atoms the action consumes (the room centre one walks away from) may vanish meanwhile.
            triggered = self._sub_state <= state or not self._kept <= state
        else:
            triggered = True  # "on_change", or the subgoal is the final goal: S changed
        if not triggered:
            self._unsettled_steps = 0
            return False
        # With replan_patience, only once the change has lasted: a noisy atom that flickers for a
        # step does not throw the action over.
        self._unsettled_steps += 1
        return self._unsettled_steps > self.replan_patience

    def _abstract(self, obs: dict, achieved: np.ndarray) -> frozenset[str]:
        self._final_goal = self.layout.final_goal(obs, achieved)
        return self.domain.abstraction.state(achieved, self._final_goal)

    def _replan(self, obs: dict, achieved: np.ndarray, state: frozenset[str]) -> None:
        if self._goal_changed(obs):
            self._env_goal = np.asarray(obs["desired_goal"]).tobytes()
            self._goal = self.domain.abstraction.goal(self._final_goal)
        self._state = state
        self._unsettled_steps = 0
        plan = self._plan(state, self._goal)
        self._plan_found = plan is not None
        self.plan_length = len(plan) if plan is not None else -1
        if plan is not None:
            if self._first_plan_length < 0:
                self._first_plan_length = self._shortest_plan_length = len(plan)
            self._shortest_plan_length = min(self._shortest_plan_length, len(plan))
        self._pursuing_plan = plan is not None and len(plan) > 0
        self.next_action = plan.actions[0] if self._pursuing_plan else None
        self._sub_state = plan.next_state if self._pursuing_plan else frozenset()
        self._kept = state & self._sub_state
        if self._pursuing_plan:
            self._subgoal = ground_subgoal(
                self.layout, self.domain.by_atom, plan.next_state, achieved, self._final_goal
            )
        else:
            self._subgoal = self._final_goal.copy()
        self._subgoal_counted = False
        self._show_subgoal()

    def _show_subgoal(self) -> None:
        """Let an env that draws subgoal markers (``set_subgoal_marker``) draw this one."""
        marker = getattr(self.env.unwrapped, "set_subgoal_marker", None)
        if marker is not None:
            marker({name: self._subgoal[self.layout.index(name)] for name in self.layout.names})

    def render(self):
        """The env's frame; a MuJoCo env without markers of its own (gymnasium-robotics' Fetch) gets
        a translucent sphere at each 3-d slot of the subgoal."""
        unwrapped = self.env.unwrapped
        renderer = getattr(unwrapped, "mujoco_renderer", None)
        if not hasattr(unwrapped, "set_subgoal_marker") and renderer is not None and unwrapped.render_mode:
            viewer = renderer._get_viewer(unwrapped.render_mode)  # gymnasium's renderer has no public getter
            for name in self.layout.names:
                if self.layout.slot(name).dim == 3:
                    xyz = self._subgoal[self.layout.index(name)]
                    viewer.add_marker(pos=xyz, size=np.full(3, 0.02), rgba=np.array([0.1, 0.4, 1.0, 0.6]))
        return self.env.render()

    def _plan(self, state: frozenset[str], goal: frozenset[str]) -> Plan | None:
        start = time.perf_counter()
        try:
            plan = self.planner.plan(state, goal)
        except SearchLimitReached as limit:
            self.search_limit_count += 1
            self.episode_no_plan += 1
            message = f"no plan from S={sorted(state)} to G={sorted(goal)}: {limit}"
            if self.on_no_plan == "raise":
                raise NoPlanError(message + "; raise max_nodes or time_limit, or try search='gbfs_ff'") from limit
            if not self._warned_no_plan:
                warnings.warn(message + "; the subgoal falls back to the final goal (counted in info)", stacklevel=3)
                self._warned_no_plan = True
            return None
        finally:
            self._planner_time += time.perf_counter() - start
        if plan is None:
            self.no_plan_count += 1
            self.episode_no_plan += 1
            message = f"no plan from S={sorted(state)} to G={sorted(goal)}"
            if self.on_no_plan == "raise":
                raise NoPlanError(message + "; check the domain's actions or the predicate thresholds")
            if not self._warned_no_plan:
                warnings.warn(message + "; the subgoal falls back to the final goal (counted in info)", stacklevel=3)
                self._warned_no_plan = True
        return plan

    # Goal env interface ------------------------------------------------------------------------

    def compute_reward(self, achieved_goal: np.ndarray, desired_goal: np.ndarray, info: Any = None) -> np.ndarray:
        """Sparse reward, vectorised: 0 where the goal is reached (every slot within its threshold,
        and with ``reach_requires_atoms`` the goal's atoms held), else -1."""
        for name, goal in (("achieved_goal", achieved_goal), ("desired_goal", desired_goal)):
            if np.shape(goal)[-1:] != (self.layout.dim,):
                raise ValueError(
                    f"compute_reward: {name} has shape {np.shape(goal)}, the wrapper's goals have {self.layout.dim} "
                    f"values ({', '.join(self.layout.names)}); pass the wrapper's own goal vectors"
                )
            if not np.isfinite(goal).all():
                raise ValueError(f"compute_reward: {name} holds NaN or inf; check the env or the noise wrapper")
        return -(~self._reached(achieved_goal, desired_goal)).astype(np.float32)[()]  # scalar for one goal

    def _reached(self, achieved: np.ndarray, desired: np.ndarray) -> np.ndarray:
        reached = self.layout.reached(achieved, desired)
        if self.reach_requires_atoms:
            reached = reached & self.domain.abstraction.atoms_kept(achieved, desired)
        return reached

    @property
    def subgoal(self) -> np.ndarray:
        return self._subgoal.copy()

    @property
    def final_goal(self) -> np.ndarray:
        return self._final_goal.copy()

    @property
    def abstract_state(self) -> frozenset[str]:
        """S of the latest observation (the plan may have been made from an earlier S)."""
        return self._observed_state

    @property
    def goal_atoms(self) -> frozenset[str]:
        return self._goal

    # Helpers -----------------------------------------------------------------------------------

    def _read(self, obs: dict) -> np.ndarray:
        for key in OBS_KEYS:
            if not np.isfinite(obs[key]).all():
                bad = np.flatnonzero(~np.isfinite(np.asarray(obs[key]).ravel())).tolist()
                raise ValueError(
                    f"the env returned a non-finite observation: {key}[{bad}] is NaN or inf. The planner "
                    f"cannot abstract it; check the env's physics (a blown-up simulation) or a noise wrapper"
                )
        return self.layout.read(obs)

    def _goal_changed(self, obs: dict) -> bool:
        return np.asarray(obs["desired_goal"]).tobytes() != self._env_goal

    @property
    def plan_progress(self) -> int:
        """Plan steps done this episode: the first plan's length less the shortest plan since.

        Unlike ``subgoals_reached`` it does not grow when the agent loses an atom and wins it back
        (a block slipping, a gripper dithering at a threshold), so it is the paper's Fig. 4 measure.
        """
        return max(self._first_plan_length - self._shortest_plan_length, 0)

    def _observation(self, obs: dict, achieved: np.ndarray) -> dict[str, np.ndarray]:
        return {"observation": obs["observation"], "achieved_goal": achieved, "desired_goal": self._subgoal.copy()}

    def _reset_episode_stats(self) -> None:
        self.subgoals_reached = 0
        self.episode_no_plan = 0
        self.plan_length = -1
        self._first_plan_length = -1
        self._shortest_plan_length = -1
        self.next_action: str | None = None
        self._planner_time = 0.0
        self._env_goal = b""

    def _info(self, info: dict, achieved: np.ndarray, switched: bool | None) -> dict:
        """The env's info with the final goal's success and the episode's planner statistics;
        ``switched`` is None at reset."""
        info = dict(info)
        keys = (self.success_key,) if self.success_key is not None else ("is_success", "success")
        key = next((k for k in keys if k in info), None)
        if key is not None:  # the env's own success judges the final goal; else the slots do
            info["is_success"] = float(info[key])
        else:
            if switched is not None and not self._warned_success:  # reset infos seldom report success
                warnings.warn(
                    f"the env's info has no {' or '.join(map(repr, keys))}: is_success is judged by the slots "
                    "(each within its threshold of the final goal); pass success_key= if it has another name",
                    stacklevel=3,
                )
                self._warned_success = True
            info["is_success"] = float(self.layout.reached(achieved, self._final_goal))
        info.update(
            plan_length=self.plan_length,
            plan_found=self._plan_found,
            subgoal_is_final_goal=not self._pursuing_plan,
            subgoals_reached=self.subgoals_reached,
            plan_progress=self.plan_progress,
            subgoal_switched=bool(switched),
            episode_no_plan=self.episode_no_plan,
            planner_time=self._planner_time,
            planner_cache_hits=self.planner.hits,
            planner_cache_misses=self.planner.misses,
        )
        return info


def _registered_domain(env: gym.Env, domain_kwargs: dict[str, Any] | None) -> PlanningDomain:
    from sb3_plan.domains import ENV_DOMAINS, make

    env_id = env.spec.id if env.spec is not None else None
    if env_id not in ENV_DOMAINS:
        raise ValueError(
            f"no domain is registered for env {env_id!r} (known: {sorted(ENV_DOMAINS)}); pass domain=, a "
            "PlanningDomain or the name of one in sb3_plan.domains"
        )
    name, kwargs = ENV_DOMAINS[env_id]
    return make(name, **{**kwargs, **(domain_kwargs or {})})


def _check_goal_env(env: gym.Env) -> None:
    space = env.observation_space
    if not isinstance(space, spaces.Dict) or not all(k in space.spaces for k in OBS_KEYS):
        raise TypeError(
            f"PlannerSubgoalWrapper needs a goal env whose observation space is a Dict with keys {OBS_KEYS}; "
            f"got {space}. Wrap a gymnasium-robotics style goal env, or expose your env's goal that way"
        )
