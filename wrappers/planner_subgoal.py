"""PlannerSubgoalWrapper: a goal env whose desired goal is the planner's next subgoal."""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass
from typing import Any, Literal

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from sb3_plan.domain import PlanningDomain
from sb3_plan.grounding import bound_slots, ground_subgoal
from sb3_plan.planning import CachedPlanner, NoPlanError, Plan, SearchLimitReached
from sb3_plan.planning.pyperplan_planner import SearchName
from sb3_plan.replanning import ActivePlan, ReplanRule
from sb3_plan.slots import OBS_KEYS


@dataclass
class EpisodeStats:
    """What one episode's planning did; :meth:`PlannerSubgoalWrapper.step`'s ``info`` reports it."""

    subgoals_reached: int = 0
    no_plan: int = 0
    first_plan_length: int = -1
    shortest_plan_length: int = -1
    subgoal_counted: bool = False
    planner_time: float = 0.0  # this step's

    def planned(self, plan: ActivePlan) -> None:
        self.subgoal_counted = False
        if plan.found:
            if self.first_plan_length < 0:
                self.first_plan_length = self.shortest_plan_length = plan.length
            self.shortest_plan_length = min(self.shortest_plan_length, plan.length)

    def reached(self, plan: ActivePlan) -> None:
        if plan.pursuing and not self.subgoal_counted:
            self.subgoals_reached += 1
            self.subgoal_counted = True

    @property
    def plan_progress(self) -> int:
        """Plan steps done: the first plan's length less the shortest plan since. Unlike
        ``subgoals_reached`` it does not grow when an atom is lost and won back (the paper's Fig. 4)."""
        return max(self.first_plan_length - self.shortest_plan_length, 0)


class PlannerSubgoalWrapper(gym.Wrapper):
    """Turn a goal-conditioned env into a subgoal-conditioned one: abstract, plan, ground, swap the goal.

    Example::

        >>> import gymnasium as gym, gymnasium_robotics
        >>> from sb3_plan.wrappers import PlannerSubgoalWrapper
        >>> gym.register_envs(gymnasium_robotics)
        >>> env = PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"))  # the env's registered domain
        >>> obs, info = env.reset(seed=0)
        >>> obs["desired_goal"].shape, info["plan_length"]
        ((6,), 2)

    Observation: ``observation`` is the env's own; ``achieved_goal`` is the slot vector (k = 3 per
    slot); ``desired_goal`` is the grounded subgoal. The reward is the sparse reward of
    :meth:`compute_reward` on the returned ``achieved_goal`` / ``desired_goal`` (0 when every slot
    is within its threshold, and with ``reach_requires_atoms`` the goal's atoms hold; else -1), so
    HER relabelling and SB3's ``check_env`` agree with it.

    Which slots a subgoal constrains (``subgoal_slots``): ``"held"`` (the seed paper's Algorithm 1)
    holds every slot that no atom of G_sub sets at its value at planning time, and the reward tests
    every slot. ``"free"`` leaves those slots out of the reward, and the goal vectors carry the
    mask: both ``achieved_goal`` and ``desired_goal`` are the k values followed by one 0/1 per slot
    (1: the reward tests it), the current subgoal's mask in both. :meth:`compute_reward` reads the
    mask of ``desired_goal``, so a goal that HER relabels from a later ``achieved_goal`` keeps the
    mask the agent was pursuing then, and the state it had then reaches it. A push that moves the
    block without saying where the gripper ends then asks nothing of the gripper, and a block no
    atom mentions may settle or slide.

    When the subgoal is recomputed: at ``reset``, and after a step that :class:`~sb3_plan.replanning.ReplanRule`
    says ends the plan's first action (S changed and the action is over, the env's goal changed,
    or the subgoal is the final goal and S changed). Then the (cached) planner plans from S to G
    and G_sub is grounded from the current achieved goal (Algorithm 1); between two plans the
    subgoal stays fixed. With no plan (unsolvable, search limit) or an empty one (G already holds)
    the subgoal is the final goal; ``info`` counts these cases. The transition on which the
    subgoal changes carries the old subgoal in ``obs``, the new one in ``next_obs`` and the new
    one's reward, and SB3 stores it as is.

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
        reach_requires_atoms: a (sub)goal counts as reached, in the reward and for re-planning,
            only while every atom that holds in it holds in the achieved state too; None (the
            default) takes the domain's choice (on for the blocks and tool-use domains). A stale
            subgoal (``gripper_at o1`` grounded where the block was before a push) then pays -1. A
            function of the two vectors, so HER relabels with it.
        replan_patience: a change of S that would re-plan does so only once it has lasted more than
            this many steps in a row (for noisy observations); 0 re-plans on the first step.
        settle_steps: the plan moves on from an action only once its subgoal has been reached (or its
            effects have held) for more than this many steps in a row, so objects come to rest first
            (a block carried through its target at speed is not let go there); 0 moves on at once.
        settle_actions: a regular expression (``re.match``) naming the actions that settle; the
            others move on at once. None (the default): every action. The blocks domain's placements
            are ``"move_o"`` (``move_oX_to_target``, ``move_oX_on_oY``; not the gripper's reach).
        subgoal_slots: ``"held"`` or ``"free"`` (above): whether the slots that no atom of the
            subgoal sets hold their planning-time value or are left free, the mask in the goals.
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
        reach_requires_atoms: bool | None = None,
        replan_patience: int = 0,
        settle_steps: int = 0,
        settle_actions: str | None = None,
        success_key: str | None = None,
        subgoal_slots: Literal["held", "free"] = "held",
    ):
        super().__init__(env)
        _check_goal_env(env)
        self.domain = _resolve_domain(env, domain, domain_kwargs)
        self.layout = self.domain.layout
        self.layout.validate_against(env.observation_space)
        self.planner = CachedPlanner(self.domain.make_planner(search, max_nodes, time_limit))
        if on_no_plan not in ("final_goal", "raise"):
            raise ValueError(f"on_no_plan must be 'final_goal' or 'raise', got {on_no_plan!r}")
        self.on_no_plan = on_no_plan
        self.reach_requires_atoms = (
            self.domain.reach_requires_atoms if reach_requires_atoms is None else bool(reach_requires_atoms)
        )
        self.replan = ReplanRule(replan_patience, settle_steps, settle_actions)
        self.success_key = success_key
        if subgoal_slots not in ("held", "free"):
            raise ValueError(f"subgoal_slots must be 'held' or 'free', got {subgoal_slots!r}")
        self.free_slots = subgoal_slots == "free"
        n_slots = len(self.layout.names)
        # the final goal's mask: the slots the env's goal constrains (all of them when held)
        self._goal_mask = np.array([s.goal_from is not None or not self.free_slots for s in self.layout.slots])
        if self.free_slots:
            low = np.concatenate([np.full(self.layout.dim, -np.inf), np.zeros(n_slots)])
            high = np.concatenate([np.full(self.layout.dim, np.inf), np.ones(n_slots)])
            goal_box = spaces.Box(low, high, dtype=np.float64)
        else:
            goal_box = spaces.Box(-np.inf, np.inf, shape=(self.layout.dim,), dtype=np.float64)
        self.observation_space = spaces.Dict(
            {"observation": env.observation_space["observation"], "achieved_goal": goal_box, "desired_goal": goal_box}
        )
        self.no_plan_count = self.search_limit_count = 0
        self._warned = set()
        self._env_goal = b""
        self._goal_atoms: frozenset[str] = frozenset()
        self.stats = EpisodeStats()

    # The pipeline ------------------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        self.stats, self._env_goal = EpisodeStats(), b""
        self.replan.reset()
        achieved, final_goal, goal_changed = self._read(obs)
        self.state = self.domain.abstraction.state(achieved, final_goal)
        self.plan = self._make_plan(self.state, achieved, final_goal, goal_changed)
        return self._observation(obs, achieved), self._info(info, achieved, final_goal, switched=None)

    def step(self, action):
        obs, _, terminated, truncated, info = self.env.step(action)
        self.stats.planner_time = 0.0
        achieved, final_goal, goal_changed = self._read(obs)  # read
        self.state = self.domain.abstraction.state(achieved, final_goal)  # abstract
        reached = bool(self._reached(achieved, self.plan.subgoal, self._tested()))
        if reached:
            self.stats.reached(self.plan)
        switched = False
        if self.replan(self.plan, self.state, reached, goal_changed):  # decide
            previous = self.plan
            self.plan = self._make_plan(self.state, achieved, final_goal, goal_changed)  # plan, ground
            switched = not (
                np.array_equal(previous.subgoal, self.plan.subgoal) and np.array_equal(previous.mask, self.plan.mask)
            )
            if switched:
                reached = bool(self._reached(achieved, self.plan.subgoal, self._tested()))
        reward = 0.0 if reached else -1.0  # == compute_reward(achieved_goal, desired_goal)
        info = self._info(info, achieved, final_goal, switched)
        return self._observation(obs, achieved), reward, terminated, truncated, info

    def _make_plan(
        self, state: frozenset[str], achieved: np.ndarray, final_goal: np.ndarray, goal_changed: bool
    ) -> ActivePlan:
        """Plan from S to G and ground the plan's next state (the final goal without a plan)."""
        if goal_changed:
            self._goal_atoms = self.domain.abstraction.goal(final_goal)
        plan = self._search(state, self._goal_atoms)
        if plan is not None and len(plan) > 0:
            subgoal = ground_subgoal(self.layout, self.domain.by_atom, plan.next_state, achieved, final_goal)
            mask = (
                bound_slots(self.layout, self.domain.by_atom, plan.next_state)
                if self.free_slots
                else np.ones(len(self.layout.names), dtype=bool)
            )
            active = ActivePlan(state, self._goal_atoms, plan.actions[0], plan.next_state, subgoal, mask, len(plan))
        else:
            length = len(plan) if plan is not None else -1
            active = ActivePlan(
                state, self._goal_atoms, None, frozenset(), final_goal.copy(), self._goal_mask.copy(), length
            )
        self.stats.planned(active)
        self._show_subgoal(active.subgoal)
        return active

    def _search(self, state: frozenset[str], goal: frozenset[str]) -> Plan | None:
        start = time.perf_counter()
        try:
            plan = self.planner.plan(state, goal)
            problem = None if plan is not None else "no plan"
        except SearchLimitReached as limit:
            plan, problem = None, f"no plan: {limit}"
            self.search_limit_count += 1
        finally:
            self.stats.planner_time += time.perf_counter() - start
        if problem is None:
            return plan
        self.no_plan_count += problem == "no plan"
        self.stats.no_plan += 1
        message = f"{problem} from S={sorted(state)} to G={sorted(goal)}"
        if self.on_no_plan == "raise":
            fix = "check the domain's actions or the predicate thresholds" if problem == "no plan" else (
                "raise max_nodes or time_limit, or try search='gbfs_ff'"
            )  # fmt: skip
            raise NoPlanError(f"{message}; {fix}")
        self._warn_once("no_plan", message + "; the subgoal falls back to the final goal (counted in info)")
        return None

    # Goal env interface ------------------------------------------------------------------------

    def compute_reward(self, achieved_goal: np.ndarray, desired_goal: np.ndarray, info: Any = None) -> np.ndarray:
        """Sparse reward, vectorised: 0 where the goal is reached (every slot within its threshold,
        with free slots every slot that ``desired_goal``'s mask keeps, and with
        ``reach_requires_atoms`` the goal's atoms held), else -1."""
        size = self.layout.masked_dim if self.free_slots else self.layout.dim
        for name, goal in (("achieved_goal", achieved_goal), ("desired_goal", desired_goal)):
            if np.shape(goal)[-1:] != (size,):
                what = f"{self.layout.dim} values ({', '.join(self.layout.names)})" + (
                    f" and a mask of {len(self.layout.names)}" if self.free_slots else ""
                )
                raise ValueError(
                    f"compute_reward: {name} has shape {np.shape(goal)}, the wrapper's goals have {what}; "
                    "pass the wrapper's own goal vectors"
                )
            if not np.isfinite(goal).all():
                raise ValueError(f"compute_reward: {name} holds NaN or inf; check the env or the noise wrapper")
        if self.free_slots:
            (achieved_goal, _), (desired_goal, mask) = (
                self.layout.split_mask(achieved_goal),
                self.layout.split_mask(desired_goal),
            )
        else:
            mask = None
        return -(~self._reached(achieved_goal, desired_goal, mask)).astype(np.float32)[()]  # scalar for one goal

    def _tested(self) -> np.ndarray | None:
        """The active subgoal's slot mask; None with held slots (every slot tested, no masking)."""
        return self.plan.mask if self.free_slots else None

    def _reached(self, achieved: np.ndarray, desired: np.ndarray, mask: np.ndarray | None) -> np.ndarray:
        reached = self.layout.reached(achieved, desired, mask)
        if self.reach_requires_atoms and np.any(reached):  # the atoms only where the slots are reached
            lead = np.shape(reached)
            achieved, desired = (np.broadcast_to(v, (*lead, self.layout.dim)) for v in (achieved, desired))
            reached = np.array(reached)
            masked = None if mask is None else np.broadcast_to(mask, (*lead, len(self.layout.names)))[reached]
            reached[reached] = self.domain.abstraction.atoms_kept(achieved[reached], desired[reached], masked)
        return reached

    @property
    def subgoal(self) -> np.ndarray:
        """The subgoal's k values (without the mask; see :attr:`subgoal_mask`)."""
        return self.plan.subgoal.copy()

    @property
    def subgoal_mask(self) -> np.ndarray:
        """One bool per slot: whether the reward tests it (all True with held slots)."""
        return self.plan.mask.copy()

    @property
    def next_action(self) -> str | None:
        """The action the subgoal is the effect of (None: the subgoal is the final goal)."""
        return self.plan.action

    @property
    def plan_length(self) -> int:
        return self.plan.length

    @property
    def goal_atoms(self) -> frozenset[str]:
        return self._goal_atoms

    @property
    def abstract_state(self) -> frozenset[str]:
        """S of the latest observation (the plan may have been made from an earlier S)."""
        return self.state

    @property
    def final_goal(self) -> np.ndarray:
        return self._final_goal.copy()

    @property
    def subgoals_reached(self) -> int:
        return self.stats.subgoals_reached

    @property
    def plan_progress(self) -> int:
        return self.stats.plan_progress

    def render(self):
        """The env's frame; a MuJoCo env without markers of its own (gymnasium-robotics' Fetch) gets
        a translucent sphere at each 3-d slot of the subgoal."""
        unwrapped = self.env.unwrapped
        renderer = getattr(unwrapped, "mujoco_renderer", None)
        if not hasattr(unwrapped, "set_subgoal_marker") and renderer is not None and unwrapped.render_mode:
            viewer = renderer._get_viewer(unwrapped.render_mode)  # gymnasium's renderer has no public getter
            for name, tested in zip(self.layout.names, self.plan.mask):
                if tested and self.layout.slot(name).dim == 3:
                    xyz = self.plan.subgoal[self.layout.index(name)]
                    viewer.add_marker(pos=xyz, size=np.full(3, 0.02), rgba=np.array([0.1, 0.4, 1.0, 0.6]))
        return self.env.render()

    # Helpers -----------------------------------------------------------------------------------

    def _read(self, obs: dict) -> tuple[np.ndarray, np.ndarray, bool]:
        """The achieved slot vector, the final goal's, and whether the env's goal changed."""
        for key in OBS_KEYS:
            if not np.isfinite(obs[key]).all():
                bad = np.flatnonzero(~np.isfinite(np.asarray(obs[key]).ravel())).tolist()
                raise ValueError(
                    f"the env returned a non-finite observation: {key}[{bad}] is NaN or inf. The planner "
                    f"cannot abstract it; check the env's physics (a blown-up simulation) or a noise wrapper"
                )
        achieved = self.layout.read(obs)
        self._final_goal = self.layout.final_goal(obs, achieved)
        env_goal = np.asarray(obs["desired_goal"]).tobytes()
        goal_changed, self._env_goal = env_goal != self._env_goal, env_goal
        return achieved, self._final_goal, goal_changed

    def _show_subgoal(self, subgoal: np.ndarray) -> None:
        """Let an env that draws subgoal markers (``set_subgoal_marker``) draw this one."""
        marker = getattr(self.env.unwrapped, "set_subgoal_marker", None)
        if marker is not None:
            marker({name: subgoal[self.layout.index(name)] for name in self.layout.names})

    def _observation(self, obs: dict, achieved: np.ndarray) -> dict[str, np.ndarray]:
        desired = self.plan.subgoal.copy()
        if self.free_slots:
            achieved, desired = (
                self.layout.with_mask(achieved, self.plan.mask),
                self.layout.with_mask(desired, self.plan.mask),
            )
        return {"observation": obs["observation"], "achieved_goal": achieved, "desired_goal": desired}

    def _warn_once(self, what: str, message: str) -> None:
        if what not in self._warned:
            warnings.warn(message, stacklevel=4)
            self._warned.add(what)

    def _info(self, info: dict, achieved: np.ndarray, final_goal: np.ndarray, switched: bool | None) -> dict:
        """The env's info with the final goal's success and the episode's planner statistics;
        ``switched`` is None at reset (whose info seldom reports success)."""
        info = dict(info)
        keys = (self.success_key,) if self.success_key is not None else ("is_success", "success")
        key = next((k for k in keys if k in info), None)
        if key is not None:  # the env's own success judges the final goal; else the slots do
            info["is_success"] = float(info[key])
        else:
            if switched is not None:
                self._warn_once(
                    "success",
                    f"the env's info has no {' or '.join(map(repr, keys))}: is_success is judged by the slots "
                    "(each within its threshold of the final goal); pass success_key= if it has another name",
                )
            info["is_success"] = float(self.layout.reached(achieved, final_goal))
        info.update(
            plan_length=self.plan.length,
            plan_found=self.plan.found,
            subgoal_is_final_goal=not self.plan.pursuing,
            subgoals_reached=self.stats.subgoals_reached,
            plan_progress=self.stats.plan_progress,
            subgoal_switched=bool(switched),
            episode_no_plan=self.stats.no_plan,
            planner_time=self.stats.planner_time,
            planner_cache_hits=self.planner.hits,
            planner_cache_misses=self.planner.misses,
        )
        return info


def _resolve_domain(env: gym.Env, domain: PlanningDomain | str | None, kwargs: dict[str, Any] | None) -> PlanningDomain:
    from sb3_plan.domains import ENV_DOMAINS, for_env, make

    if isinstance(domain, PlanningDomain):
        if kwargs:
            raise ValueError("domain_kwargs are only used when domain is given by name or found from the env's id")
        return domain
    if isinstance(domain, str):
        return make(domain, **(kwargs or {}))
    if domain is not None:
        raise TypeError(
            f"domain must be a PlanningDomain, the name of one in sb3_plan.domains, or None (the env's "
            f"registered domain), got {domain!r}; e.g. sb3_plan.domains.blocks.domain(n_blocks=1)"
        )
    env_id = env.spec.id if env.spec is not None else None
    if env_id not in ENV_DOMAINS:
        raise ValueError(
            f"no domain is registered for env {env_id!r} (known: {sorted(ENV_DOMAINS)}); pass domain=, a "
            "PlanningDomain or the name of one in sb3_plan.domains"
        )
    return for_env(env_id, **(kwargs or {}))


def _check_goal_env(env: gym.Env) -> None:
    space = env.observation_space
    if not isinstance(space, spaces.Dict) or not all(k in space.spaces for k in OBS_KEYS):
        raise TypeError(
            f"PlannerSubgoalWrapper needs a goal env whose observation space is a Dict with keys {OBS_KEYS}; "
            f"got {space}. Wrap a gymnasium-robotics style goal env, or expose your env's goal that way"
        )
