import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_checker import check_env

import sb3_plan  # noqa: F401

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from sb3_plan.domains import rooms
from sb3_plan.envs.rooms_layout import ANT_LAYOUT, POINT_LAYOUT, RoomsLayout, four_rooms_map, grid_rooms_map
from sb3_plan.grounding import ground_subgoal
from sb3_plan.wrappers import PlannerSubgoalWrapper

ENV_ID = "sb3_plan/PointFourRooms-v0"
DOMAIN = rooms.domain()
PLANNER = DOMAIN.make_planner()


def plan_between(start_xy, goal_xy):
    state = DOMAIN.abstraction.state(np.asarray(start_xy, float), np.asarray(goal_xy, float))
    goal = DOMAIN.abstraction.goal(np.asarray(goal_xy, float))
    return PLANNER.plan(state, goal)


def test_neighbouring_room_goes_room_centre_door_room_centre_target():
    plan = plan_between([-3.5, -1.5], [-2.0, 2.5])  # 00 -> 01
    assert plan.actions == (
        "move_to_room_center_00",
        "move_to_door_0001_from_00",
        "move_to_room_center_01_from_door_0001",
        "move_to_target_in_room_01",
    )


def test_opposite_room_passes_two_doors():
    plan = plan_between([-3.5, -1.5], [3.0, 3.0])  # 00 -> 11
    doors = [a for a in plan.actions if a.startswith("move_to_door")]
    assert len(plan) == 6 and len(doors) == 2
    assert plan.actions[-1] == "move_to_target_in_room_11"


def test_at_a_door_the_plan_enters_the_next_room_instead_of_going_back():
    plan = plan_between(POINT_LAYOUT.door("0001") + [0.0, -0.1], [-2.0, 2.5])
    assert plan.actions[0] == "move_to_room_center_01_from_door_0001"


def test_goal_atoms_are_the_target_and_the_rooms_it_lies_in():
    assert DOMAIN.abstraction.goal(np.array([3.0, -3.5])) == {"(at_target)", "(target_in_room r10)"}
    in_a_doorway = DOMAIN.abstraction.goal(np.array([-3.0, 0.0]))
    assert in_a_doorway == {"(at_target)", "(target_in_room r00)", "(target_in_room r01)"}
    assert PLANNER.plan(DOMAIN.abstraction.state(np.array([3.0, 3.0]), np.array([-3.0, 0.0])), in_a_doorway)


def test_plan_states_ground_to_the_door_and_room_centres():
    start, goal = np.array([-3.5, -1.5]), np.array([3.0, 3.0])
    plan = plan_between(start, goal)
    for state in plan.states[1:]:
        subgoal = ground_subgoal(DOMAIN.layout, DOMAIN.by_atom, state, start, goal)
        places = [a for a in state if a.startswith(("(at_door", "(at_room_center", "(at_target"))]
        assert len(places) == 1
        assert places[0] in DOMAIN.abstraction.state(subgoal, goal)


def test_goal_room_differs_from_start_room_and_seeding_reproduces():
    env = gym.make(ENV_ID)
    for seed in range(20):
        obs, _ = env.reset(seed=seed)
        assert POINT_LAYOUT.room_of(obs["achieved_goal"]) != POINT_LAYOUT.room_of(obs["desired_goal"])
    a, _ = env.reset(seed=3)
    b, _ = gym.make(ENV_ID).reset(seed=3)
    np.testing.assert_array_equal(a["desired_goal"], b["desired_goal"])
    np.testing.assert_array_equal(a["observation"], b["observation"])


def test_check_env_raw_and_wrapped():
    check_env(gym.make(ENV_ID).unwrapped, warn=False)
    check_env(PlannerSubgoalWrapper(gym.make(ENV_ID), "rooms"), warn=False)


def test_two_dimensional_slot_shapes():
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), "rooms")
    obs, info = env.reset(seed=0)
    assert obs["desired_goal"].shape == (2,) and env.observation_space["desired_goal"].shape == (2,)
    assert info["plan_length"] >= 3


def test_xyz_domain_needs_a_torso_height():
    with pytest.raises(ValueError, match="torso_z"):
        rooms.domain(dim=3)


def test_an_episodic_point_ends_at_the_goal_and_a_continuing_one_runs_on():
    for continuing in (True, False):
        env = gym.make("sb3_plan/PointFourRooms-v0", continuing_task=continuing)
        env.reset(seed=0)
        point = env.unwrapped.point_env
        qpos = point.data.qpos.copy()
        qpos[:2] = env.unwrapped.goal
        point.set_state(qpos, np.zeros_like(point.data.qvel))
        _, reward, terminated, truncated, info = env.step(np.zeros(2))
        assert reward == 0 and info["is_success"] == 1 and not truncated
        assert terminated is (not continuing)


def test_action_repeat_applies_each_action_for_k_physics_steps():
    once = gym.make("sb3_plan/PointFourRooms-v0")
    repeated = gym.make("sb3_plan/PointFourRooms-v0", action_repeat=4, max_episode_steps=175)
    once.reset(seed=3)
    start = repeated.reset(seed=3)[0]["observation"]
    action = np.array([1.0, -0.5])
    for _ in range(4):
        expected = once.step(action)[0]["observation"]
    np.testing.assert_allclose(repeated.step(action)[0]["observation"], expected)
    assert not np.allclose(expected, start)
    steps = 2  # the step above and the one that truncates
    while not repeated.step(action)[3]:
        steps += 1
    assert steps == 175  # the episode keeps its 700 physics steps
    with pytest.raises(ValueError, match="action_repeat"):
        gym.make("sb3_plan/PointFourRooms-v0", action_repeat=0)


def test_rooms_given_twice_are_refused():
    with pytest.raises(ValueError, match="layout= or maze_map="):
        rooms.domain(layout="ant", maze_map=four_rooms_map())


ANT_ID = "sb3_plan/AntFourRooms-v0"


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_ant_teleported_along_its_subgoals_goes_room_door_room_target(seed):
    env = PlannerSubgoalWrapper(
        gym.make(ANT_ID), "rooms", domain_kwargs={"layout": "ant", "dim": 3, "torso_z": 0.55, "threshold": 0.4}
    )
    obs, info = env.reset(seed=seed)
    ant = env.unwrapped.ant_env
    actions = [env.next_action]
    for _ in range(12):
        qpos, qvel = ant.data.qpos.copy(), np.zeros_like(ant.data.qvel)
        qpos[:3] = env.subgoal  # set the torso on its subgoal
        ant.set_state(qpos, qvel)
        obs, _, _, _, info = env.step(np.zeros(8, dtype=np.float32))
        if env.next_action is None:
            break
        actions.append(env.next_action)
    assert info["is_success"] == 1.0
    if "from" not in actions[0]:  # unless the ant starts at its room's centre, it goes there first
        assert actions[0].startswith("move_to_room_center_")
        actions = actions[1:]
    assert actions[-1].startswith("move_to_target_in_room_")
    middle = actions[:-1]
    assert len(middle) in (2, 4), actions  # one or two doors, each followed by the next room's centre
    for door, centre in zip(middle[::2], middle[1::2]):
        assert door.startswith("move_to_door_") and centre.startswith("move_to_room_center_") and "from_door" in centre


def test_ant_check_env_and_goal_layout():
    env = gym.make(ANT_ID)
    check_env(env.unwrapped, warn=False)
    obs, _ = env.reset(seed=0)
    assert obs["achieved_goal"].shape == (3,) and obs["desired_goal"][2] == pytest.approx(0.55)
    assert ANT_LAYOUT.room_of(obs["achieved_goal"]) != ANT_LAYOUT.room_of(obs["desired_goal"])


def test_the_four_rooms_are_read_off_their_map():
    layout = RoomsLayout(four_rooms_map())
    assert layout.rooms == ("00", "01", "10", "11")
    assert layout.doors == {"0001": ("00", "01"), "0010": ("00", "10"), "0111": ("01", "11"), "1011": ("10", "11")}
    np.testing.assert_allclose(layout.door("0001"), [-3.0, 0.0])
    np.testing.assert_allclose(layout.room_center("11"), [2.5, 2.5])
    np.testing.assert_allclose(ANT_LAYOUT.door("0001"), [-6.0, 0.0])  # 2 m cells
    assert [len(cells) for cells in layout.room_cells.values()] == [16, 16, 16, 16]


def test_a_doorway_belongs_to_both_its_rooms_and_a_wall_to_the_rooms_beside_it():
    assert POINT_LAYOUT.in_room(np.array([-3.0, 0.0]), "00") and POINT_LAYOUT.in_room(np.array([-3.0, 0.0]), "01")
    assert POINT_LAYOUT.in_room(np.array([-1.0, 0.1]), "01")  # a wall cell above room 00's top row... of 01
    assert POINT_LAYOUT.room_of(np.array([[-2.0, -2.0], [3.0, 3.0]])).tolist() == ["00", "11"]


def test_a_grid_of_rooms_has_a_door_in_every_wall_between_neighbours():
    layout = RoomsLayout(grid_rooms_map(cols=3, rows=2))
    assert layout.rooms == ("00", "01", "10", "11", "20", "21")
    assert sorted(layout.doors) == ["0001", "0010", "0111", "1011", "1020", "1121", "2021"]


def test_a_corridor_two_doorways_long_is_refused():
    corridor = [[1, 1, 1, 1, 1], [1, 0, 0, 0, 1], [1, 1, 0, 1, 1], [1, 1, 0, 1, 1], [1, 0, 0, 0, 1], [1, 1, 1, 1, 1]]
    with pytest.raises(ValueError, match="does not join two rooms"):
        RoomsLayout(corridor)


def test_the_domain_plans_on_stock_point_maze_with_a_custom_map():
    from sb3_plan.controllers import point_mass

    maze_map = grid_rooms_map(cols=3, rows=1)
    raw = gym.make("PointMaze_UMaze-v3", maze_map=maze_map, continuing_task=True, max_episode_steps=500)
    env = PlannerSubgoalWrapper(raw, rooms.domain(maze_map=maze_map))
    successes = []
    for seed in range(5):
        obs, info = env.reset(seed=seed)
        assert info["plan_found"]
        done = False
        while not done:
            obs, _, terminated, truncated, info = env.step(point_mass(obs))
            done = terminated or truncated
        assert info["is_success"] == float(info["success"])  # the maze's own success key
        successes.append(info["is_success"])
    assert np.mean(successes) >= 0.8


def test_the_scripted_point_controller_solves_the_two_by_three_rooms():
    from oracle import run

    result = run("sb3_plan/PointRooms2x3-v0", episodes=10, seed=0)
    assert result["success_rate"] >= 0.9 and result["min_subgoals_reached"] >= 3


def test_the_domain_plans_on_stock_ant_maze_from_its_own_maze():
    raw = gym.make("AntMaze_UMaze-v5", maze_map=grid_rooms_map(cols=2, rows=1), continuing_task=True)
    layout = RoomsLayout.from_maze(raw.unwrapped.maze)  # 4 m cells, read off the env
    assert layout.rooms == ("00", "10") and list(layout.doors) == ["0010"]
    env = PlannerSubgoalWrapper(raw, rooms.domain(layout=layout))
    for seed in range(3):
        obs, info = env.reset(seed=seed)
        assert info["plan_found"] and env.subgoal.shape == (2,)
        assert env.next_action.startswith("move_to_room_center_")
