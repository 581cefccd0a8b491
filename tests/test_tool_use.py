import gymnasium as gym
import mujoco
import numpy as np
import pytest
from stable_baselines3.common.env_checker import check_env

import sb3_plan  # noqa: F401
from sb3_plan.controllers import fetch_rake
from sb3_plan.domains import tool_use
from sb3_plan.envs.fetch_tool_use import BEHIND, GRASP_OFFSET, OPENING_HOLD, OPENING_WIDE
from sb3_plan.grounding import ground_subgoal
from sb3_plan.wrappers import PlannerSubgoalWrapper

ENV_ID = "sb3_plan/FetchToolUse-v0"
DOMAIN = tool_use.domain()


def test_check_env_raw_and_wrapped_and_goal_layout():
    env = gym.make(ENV_ID)
    assert env.spec.max_episode_steps == 100
    check_env(env.unwrapped, warn=False)
    check_env(PlannerSubgoalWrapper(gym.make(ENV_ID), "tool_use"), warn=False)
    obs, _ = env.reset(seed=0)
    assert obs["achieved_goal"].shape == obs["desired_goal"].shape == (9,)


@pytest.mark.parametrize("joints", [(0.02, 0.02), (0.0, 0.032), (0.032, 0.0)])
def test_the_grippers_achieved_position_is_midway_between_the_fingers(joints):
    env = gym.make(ENV_ID).unwrapped
    env.reset(seed=0)
    for name, value in zip(("robot0:l_gripper_finger_joint", "robot0:r_gripper_finger_joint"), joints):
        env._utils.set_joint_qpos(env.model, env.data, name, value)
    mujoco.mj_forward(env.model, env.data)
    obs = env._get_obs()
    fingers = [env.data.body(f"robot0:{side}_gripper_finger_link").xpos for side in "lr"]
    # within 0.1 mm: the finger links sit 2 cm above the grip site, and the gripper tilts by 0.001 rad
    np.testing.assert_allclose(obs["achieved_goal"][:2], np.mean(fingers, axis=0)[:2], atol=1e-4)
    np.testing.assert_allclose(obs["achieved_goal"][2], obs["observation"][2], atol=1e-6)  # the grip site's height
    if joints[0] != joints[1]:  # pushed off centre, the point between the fingers leaves the grip site
        assert abs(obs["achieved_goal"][1] - obs["observation"][1]) == pytest.approx(0.016, abs=1e-6)


@pytest.mark.parametrize("seed", range(3))
def test_the_gripper_cannot_reach_the_block_without_the_rake(seed):
    env = gym.make(ENV_ID)
    obs, _ = env.reset(seed=seed)
    block = obs["achieved_goal"][6:9].copy()
    closest = np.inf
    for _ in range(60):  # drive the gripper straight at the block's start, as far as the arm goes
        grip = obs["achieved_goal"][:3]
        target = block + [0.0, 0.0, 0.04]  # above it, clear of the rake
        obs, *_ = env.step(np.append(np.clip((target - grip) * 10, -1, 1), 1.0).astype(np.float32))
        closest = min(closest, np.linalg.norm(obs["achieved_goal"][:2] - block[:2]))
    assert closest > 0.04, f"the gripper came within {closest:.3f} m of the block in xy"


def test_plan_is_grasp_rake_then_rake_behind_block_then_pull():
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), DOMAIN)
    env.reset(seed=0)
    assert env.goal_atoms == {"(gripper_at rake)", "(at rake obj)", "(at_target obj)"}
    plan = env.planner.plan(env.abstract_state, env.goal_atoms)
    assert plan.actions == ("move_gripper_to_rake", "move_rake_at_obj", "move_obj_to_target_by_rake")


def test_holding_the_rake_behind_the_block_the_next_step_is_the_pull():
    planner = DOMAIN.make_planner()
    plan = planner.plan(frozenset({"(gripper_at rake)", "(at rake obj)"}), frozenset({"(at_target obj)"}))
    assert plan.actions == ("move_obj_to_target_by_rake",)


@pytest.mark.parametrize("seed", range(8))
def test_grounding_invariant_on_random_env_states(seed):
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), DOMAIN)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    for _ in range(int(rng.integers(0, 40))):  # a random stretch of random actions
        obs, *_ = env.step(rng.uniform(-1, 1, 4).astype(np.float32))
    achieved, final = obs["achieved_goal"], env.final_goal
    plan = env.planner.plan(env.abstract_state, env.goal_atoms)
    for state in plan.states[1:]:
        subgoal = ground_subgoal(DOMAIN.layout, DOMAIN.by_atom, state, achieved, final)
        assert state <= DOMAIN.abstraction.state(subgoal, final)


GRASP = tool_use.domain(grasp=True)


def test_the_grasp_domain_opens_the_fingers_at_the_rake_then_closes_them_on_the_handle():
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), GRASP)
    obs, info = env.reset(seed=0)
    assert obs["achieved_goal"].shape == (10,) and np.isclose(obs["achieved_goal"][9], obs["observation"][12:14].sum())
    plan = env.planner.plan(env.abstract_state, env.goal_atoms)
    assert plan.actions == ("move_gripper_to_rake", "grasp_rake", "move_rake_at_obj", "move_obj_to_target_by_rake")
    achieved, final = obs["achieved_goal"], env.final_goal
    reach, grasp, rake = (ground_subgoal(GRASP.layout, GRASP.by_atom, s, achieved, final) for s in plan.states[1:4])
    assert np.allclose(reach[9:], OPENING_WIDE) and np.allclose(reach[:3], achieved[3:6] + GRASP_OFFSET)
    assert np.allclose(grasp[9:], OPENING_HOLD) and np.allclose(grasp[:9], reach[:9])
    assert np.allclose(rake[9:], OPENING_HOLD) and not np.allclose(rake[3:6], achieved[3:6])  # the rake moves, held


def test_holding_needs_the_gripper_at_the_grasp_point_as_well_as_the_fingers_at_the_handles_width():
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), GRASP)
    obs, _ = env.reset(seed=0)
    at_grasp = obs["achieved_goal"].copy()
    at_grasp[:3], at_grasp[9:] = at_grasp[3:6] + GRASP_OFFSET, OPENING_HOLD
    assert {"(gripper_at rake)", "(holding rake)"} <= GRASP.abstraction.state(at_grasp, env.final_goal)
    away = at_grasp.copy()
    away[2] += 0.05  # the fingers as they are, 5 cm above the handle
    assert "(holding rake)" not in GRASP.abstraction.state(away, env.final_goal)


def test_a_hold_radius_keeps_the_hold_while_the_reward_asks_for_the_gripper_slots_threshold():
    domain = tool_use.domain(grasp=True, hold_radius=0.04)
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), domain)
    obs, _ = env.reset(seed=0)
    held = obs["achieved_goal"].copy()
    held[:3], held[9:] = held[3:6] + GRASP_OFFSET, OPENING_HOLD
    risen = held.copy()
    risen[2] += 0.03  # the fingers 3 cm up the handle: past the slot's 2 cm, within the hold's 4 cm
    assert {"(gripper_at rake)", "(holding rake)"} <= domain.abstraction.state(risen, env.final_goal)
    assert "(holding rake)" not in GRASP.abstraction.state(risen, env.final_goal)
    assert env.compute_reward(held, held, None) == 0.0 and env.compute_reward(risen, held, None) == -1.0


def test_a_hold_radius_below_the_gripper_slots_threshold_is_refused():
    with pytest.raises(ValueError, match="hold_radius must be at least the gripper slot's threshold"):
        tool_use.domain(grasp=True, hold_radius=0.01)


GRASP_ACTIONS = ["move_gripper_to_rake", "grasp_rake", "move_rake_at_obj", "move_obj_to_target_by_rake"]
DETOUR = tool_use.domain(grasp=True, thresholds={"fingers": 0.01}, detour=0.2)
DETOUR_ACTIONS = [*GRASP_ACTIONS[:2], "move_rake_past_obj", *GRASP_ACTIONS[2:]]
LEGS = tool_use.domain(grasp=True, thresholds={"fingers": 0.01}, detour=0.2, pull_step=0.15)
LEGS_ACTIONS = [*DETOUR_ACTIONS[:-1], "move_obj_within_15_by_rake", DETOUR_ACTIONS[-1]]  # seed 0: within 30 cm


def test_the_detour_takes_the_rake_past_the_block_beside_its_row_before_the_point_behind_it():
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), DETOUR)
    obs, _ = env.reset(seed=0)
    plan = env.planner.plan(env.abstract_state, env.goal_atoms)
    assert list(plan.actions) == DETOUR_ACTIONS
    achieved, final = obs["achieved_goal"], env.final_goal
    past, at = (ground_subgoal(DETOUR.layout, DETOUR.by_atom, s, achieved, final) for s in plan.states[3:5])
    block, rake = achieved[6:9], achieved[3:6]
    side = np.sign(rake[1] - block[1])
    assert np.allclose(past[3:6] - block, [tool_use.PAST_X, 0.2 * side, 0.0])
    assert np.allclose(past[:3], past[3:6] + GRASP_OFFSET) and np.allclose(past[9:], OPENING_HOLD)
    assert np.allclose(at[3:6] - block, BEHIND * [1.0, side, 1.0])  # behind it, on the same side


@pytest.mark.parametrize(
    "domain, subgoal_slots, actions",
    [
        (GRASP, "held", GRASP_ACTIONS),
        (GRASP, "free", GRASP_ACTIONS),
        (DETOUR, "held", DETOUR_ACTIONS),
        (LEGS, "held", LEGS_ACTIONS),
    ],
    ids=["grasp-held", "grasp-free", "detour-held", "legs-held"],
)
def test_the_scripted_controller_solves_the_grasp_domains_through_every_step(domain, subgoal_slots, actions):
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), domain, subgoal_slots=subgoal_slots)
    obs, _ = env.reset(seed=0)
    taken = [env.next_action]
    for _ in range(100):
        obs, _, terminated, truncated, info = env.step(fetch_rake(obs))
        if env.next_action not in (None, taken[-1]):
            taken.append(env.next_action)
        if info["is_success"] or terminated or truncated:
            break
    assert info["is_success"] and info["plan_progress"] == len(actions)
    assert taken == actions


def test_the_pull_in_legs_ends_each_leg_pull_step_nearer_the_target_with_the_rake_behind_the_block():
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), LEGS)
    obs, _ = env.reset(seed=1)
    achieved, final = obs["achieved_goal"].copy(), env.final_goal
    assert np.linalg.norm(achieved[6:9] - final[6:9]) > 0.33  # this start needs both legs
    plan = env.planner.plan(env.abstract_state, env.goal_atoms)
    assert list(plan.actions[4:]) == ["move_obj_within_30_by_rake", "move_obj_within_15_by_rake", DETOUR_ACTIONS[-1]]
    side = np.sign(achieved[4] - achieved[7])
    for state, radius in zip(plan.states[5:], (0.3, 0.15, 0.0)):
        subgoal = ground_subgoal(LEGS.layout, LEGS.by_atom, state, achieved, final)
        block = subgoal[6:9]
        assert np.linalg.norm(block - final[6:9]) == pytest.approx(radius, abs=1e-9)
        assert np.allclose(subgoal[3:6] - block, BEHIND * [1.0, side, 1.0])
        assert np.allclose(subgoal[:3], subgoal[3:6] + GRASP_OFFSET)
        # the leg's own atom holds at its end, and the one after it does not yet
        atoms = LEGS.abstraction.state(subgoal, final)
        assert tool_use.within_atom(radius) in atoms if radius else "(at_target obj)" in atoms
        assert radius != 0.3 or tool_use.within_atom(0.15) not in atoms


@pytest.mark.parametrize("pull_step", [0.03, 0.45, -0.1])
def test_a_pull_step_outside_the_blocks_threshold_and_the_longest_pull_is_refused(pull_step):
    with pytest.raises(ValueError, match="pull_step must be more than the block's threshold"):
        tool_use.domain(grasp=True, pull_step=pull_step)


def test_the_legs_radii_are_the_multiples_of_the_step_below_the_longest_pull():
    assert tool_use.pull_radii(0.15) == [0.3, 0.15]
    assert tool_use.pull_radii(0.1) == [0.4, 0.3, 0.2, 0.1]
    assert tool_use.pull_radii(0.2) == [0.4, 0.2]
    assert [tool_use.leg_radius(tool_use.leg_action(r)) for r in tool_use.pull_radii(0.12)] == [0.36, 0.24, 0.12]
    assert tool_use.leg_radius("move_obj_to_target_by_rake") is None and tool_use.leg_radius(None) is None
