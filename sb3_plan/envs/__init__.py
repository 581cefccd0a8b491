"""The seed paper's task envs, registered under the ``sb3_plan/`` namespace on ``import sb3_plan``.

``PAIRED_DOMAINS`` says which planning domain (by name, with its keyword arguments) each env
pairs with; the envs themselves know nothing of planning.
"""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

from sb3_plan.envs.rooms_layout import grid_rooms_map

PAIRED_DOMAINS: dict[str, tuple[str, dict]] = {}


def _register(env_id: str, entry_point: str, max_episode_steps: int, kwargs: dict, domain: tuple[str, dict]) -> None:
    if env_id not in registry:
        register(id=env_id, entry_point=entry_point, max_episode_steps=max_episode_steps, kwargs=kwargs)
    PAIRED_DOMAINS[env_id] = domain


for _n in (1, 2, 3, 4):
    _register(
        f"sb3_plan/FetchStack{_n}-v0",
        "sb3_plan.envs.fetch_stack:FetchStackEnv",
        max_episode_steps=50 * _n,
        kwargs={"n_blocks": _n},
        domain=("blocks", {"n_blocks": _n, "gripper_in_goal": True}),
    )

_register(
    "sb3_plan/PointFourRooms-v0",
    "sb3_plan.envs.point_rooms:PointRoomsEnv",
    max_episode_steps=700,
    kwargs={},
    domain=("rooms", {"layout": "point", "dim": 2, "threshold": 0.45}),
)

_register(
    "sb3_plan/PointRooms2x3-v0",
    "sb3_plan.envs.point_rooms:PointRoomsEnv",
    max_episode_steps=700,
    kwargs={"maze_map": grid_rooms_map(cols=3, rows=2)},
    domain=("rooms", {"maze_map": grid_rooms_map(cols=3, rows=2), "dim": 2, "threshold": 0.45}),
)

_register(
    "sb3_plan/AntFourRooms-v0",
    "sb3_plan.envs.ant_four_rooms:AntFourRoomsEnv",
    max_episode_steps=700,
    kwargs={},
    domain=("rooms", {"layout": "ant", "dim": 3, "threshold": 0.4, "torso_z": 0.55}),
)

for _mixture, _counts in (("sb3_plan/FetchStackMix-v0", (1, 2, 3)), ("sb3_plan/FetchStackMix2-v0", (1, 2))):
    if _mixture not in registry:  # planner-wrapped already: no paired domain to add
        register(
            id=_mixture,
            entry_point="sb3_plan.wrappers.object_count_mixture:fetch_stack_mixture",
            kwargs={"counts": _counts},
        )

_register(
    "sb3_plan/FetchToolUse-v0",
    "sb3_plan.envs.fetch_tool_use:FetchToolUseEnv",
    max_episode_steps=100,
    kwargs={},
    domain=("tool_use", {}),
)
