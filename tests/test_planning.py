from pathlib import Path

import pytest

from sb3_plan import PDDLError, PlanningDomain, Predicate, SearchLimitReached, Slot
from sb3_plan.domains import blocks
from sb3_plan.planning import CachedPlanner, PyperplanPlanner, StripsAction, StripsDomain


def tower_goal(n):
    objs = blocks.block_names(n)
    return frozenset({"(at_target o1)", "(gripper_at_target)"} | {f"(on {objs[i]} {objs[i - 1]})" for i in range(1, n)})


@pytest.mark.parametrize(
    "n, expected",
    [
        (1, ["move_gripper_to_o1", "move_o1_to_target", "move_gripper_to_target"]),
        (
            2,
            [
                "move_gripper_to_o1",
                "move_o1_to_target",
                "move_gripper_to_o2",
                "move_o2_on_o1",
                "move_gripper_to_target",
            ],
        ),
        (
            3,
            # The paper's six subgoals, then the gripper to its target.
            [
                "move_gripper_to_o1",
                "move_o1_to_target",
                "move_gripper_to_o2",
                "move_o2_on_o1",
                "move_gripper_to_o3",
                "move_o3_on_o2",
                "move_gripper_to_target",
            ],
        ),
    ],
)
def test_blocks_plans_match_the_paper(n, expected):
    planner = blocks.domain(n_blocks=n).make_planner()
    plan = planner.plan(frozenset(), tower_goal(n))
    assert list(plan.actions) == expected
    assert plan.states[-1] >= tower_goal(n)


def test_plan_from_a_half_built_tower_continues_it():
    planner = blocks.domain(n_blocks=3).make_planner()
    state = frozenset({"(at_target o1)", "(on o2 o1)"})
    plan = planner.plan(state, tower_goal(3))
    assert plan.actions[:2] == ("move_gripper_to_o3", "move_o3_on_o2")
    assert plan.next_state == state | {"(gripper_at o3)"}


def test_placing_a_block_deletes_its_other_location():
    planner = blocks.domain(n_blocks=2).make_planner()
    plan = planner.plan(frozenset({"(at_target o2)", "(gripper_at o2)"}), frozenset({"(on o2 o1)"}))
    assert plan.actions == ("move_o2_on_o1",)
    assert "(at_target o2)" not in plan.states[1]


def test_with_lift_the_gripper_rises_over_each_block_it_put_down_before_it_moves_on():
    planner = blocks.domain(n_blocks=3, lift=0.1).make_planner()
    plan = planner.plan(frozenset(), tower_goal(3))
    assert list(plan.actions) == [
        "move_gripper_to_o1", "move_o1_to_target", "lift_from_o1",
        "move_gripper_to_o2", "move_o2_on_o1", "lift_from_o2",
        "move_gripper_to_o3", "move_o3_on_o2", "lift_from_o3",
        "move_gripper_to_target",
    ]  # fmt: skip
    assert plan.states[3] == frozenset({"(at_target o1)", "(gripper_over o1)", "(rests o1)"})
    # a gripper already away from every block goes straight on
    assert planner.plan(frozenset({"(at_target o1)"}), tower_goal(2)).actions[0] == "move_gripper_to_o2"


def test_lift_grounds_the_gripper_straight_over_the_block():
    import numpy as np

    from sb3_plan.grounding import ground_subgoal

    domain = blocks.domain(n_blocks=2, gripper_in_goal=True, lift=0.1)
    z = blocks.FETCH_TABLE_Z
    achieved = np.array([1.3, 0.7, z + 0.02, 1.3, 0.7, z, 1.2, 0.8, z])  # o1 put down, the gripper at it
    goal = np.array([1.1, 0.9, 0.6, 1.3, 0.7, z, 1.3, 0.7, z + 0.05])
    state = domain.abstraction.state(achieved, goal)
    assert state == {"(gripper_at o1)", "(at_target o1)", "(rests o1)", "(rests o2)"}
    plan = domain.make_planner().plan(state, domain.abstraction.goal(goal))
    assert plan.actions[0] == "lift_from_o1"
    subgoal = ground_subgoal(domain.layout, domain.by_atom, plan.next_state, achieved, goal)
    np.testing.assert_allclose(subgoal[:3], [1.3, 0.7, z + 0.1])  # 10 cm over the block's centre
    np.testing.assert_allclose(subgoal[3:], achieved[3:])  # the blocks stay


def test_a_gripper_carrying_a_block_over_another_is_at_the_one_it_carries():
    import numpy as np

    domain = blocks.domain(n_blocks=2, gripper_in_goal=True, lift=0.1)
    z = blocks.FETCH_TABLE_Z
    # o1 carried over o2 at o2's lift height: nearer to "over o2" (0.5 cm) than to "at o1" (1 cm)
    achieved = np.array([1.3, 0.7, z + 0.105, 1.3, 0.7, z + 0.075, 1.3, 0.7, z])
    goal = np.array([1.1, 0.9, 0.6, 1.3, 0.7, z, 1.3, 0.7, z + 0.05])
    state = domain.abstraction.state(achieved, goal)
    assert "(gripper_at o1)" in state and "(gripper_over o2)" not in state
    achieved[3:6] = [1.2, 0.8, z]  # o1 put down elsewhere: now the gripper is over o2
    assert "(gripper_over o2)" in domain.abstraction.state(achieved, goal)


def test_a_lift_lets_a_block_held_in_the_air_come_to_rest_on_what_lies_under_it():
    import numpy as np

    from sb3_plan.grounding import ground_subgoal

    domain = blocks.domain(n_blocks=2, gripper_in_goal=True, lift=0.1)
    z = blocks.FETCH_TABLE_Z
    goal = np.array([1.1, 0.9, 0.6, 1.3, 0.7, z, 1.3, 0.7, z + 0.05])
    planner = domain.make_planner()
    for o1, o2_z in (([1.2, 0.8, z], z), ([1.385, 0.7, z], z + 0.05)):  # o1 aside, then 1.5 cm off under o2
        o2 = [1.4, 0.7, z + 0.09]  # a failed carry: o2 held 9 cm up, o1 knocked off its target
        achieved = np.array([1.4, 0.7, z + 0.11, *o1, *o2])
        state = domain.abstraction.state(achieved, goal)
        assert state == {"(gripper_at o2)", "(rests o1)"}
        plan = planner.plan(state, domain.abstraction.goal(goal))
        assert plan.actions[0] == "lift_from_o2" and "(rests o2)" in plan.next_state
        subgoal = ground_subgoal(domain.layout, domain.by_atom, plan.next_state, achieved, goal)
        np.testing.assert_allclose(subgoal[6:], [1.4, 0.7, o2_z])  # down on the table, or on o1's top
        np.testing.assert_allclose(subgoal[:3], [1.4, 0.7, o2_z + 0.1])  # the gripper 10 cm over it there
        assert domain.abstraction.state(subgoal, goal) >= {"(gripper_over o2)"}


def test_a_block_rests_beside_its_place_carrying_it_ends_that_and_the_lift_restores_it():
    import numpy as np

    domain = blocks.domain(n_blocks=2, gripper_in_goal=True, lift=0.1)
    z = blocks.FETCH_TABLE_Z
    goal = np.array([1.1, 0.9, 0.6, 1.3, 0.7, z, 1.3, 0.7, z + 0.05])
    assert domain.abstraction.goal(goal) == {
        "(at_target o1)", "(on o2 o1)", "(rests o1)", "(rests o2)", "(gripper_at_target)"
    }  # fmt: skip
    side_by_side = np.array([1.1, 0.9, 0.6, 1.3, 0.7, z, 1.31, 0.7, z - 0.004])  # o2 lower, but not under o1
    assert {"(rests o1)", "(rests o2)", "(at_target o1)"} <= domain.abstraction.state(side_by_side, goal)
    actions = {a.name: a for a in blocks.strips_domain(2, lift=True, rests=True).actions}
    assert "(rests o1)" in actions["lift_from_o1"].add and "(rests o1)" in actions["move_o1_on_o2"].delete
    assert "(rests o1)" in actions["move_o1_to_target"].delete
    assert not any("rests" in atom for atom in actions["move_gripper_to_o1"].add + actions["move_gripper_to_o1"].delete)
    # one block, whose target may be in the air: no table height, so its lift keeps the block in place
    assert not any("rests" in p.atom for p in blocks.domain(n_blocks=1, gripper_in_goal=True, lift=0.1).predicates)
    with pytest.raises(ValueError, match="rests is an effect of lift_from_oX: it needs lift=True"):
        blocks.strips_domain(2, rests=True)


def test_with_hover_a_block_goes_straight_over_the_one_below_then_down_onto_it():
    import gymnasium as gym
    import numpy as np

    from sb3_plan.grounding import ground_subgoal
    from sb3_plan.wrappers import PlannerSubgoalWrapper, SubgoalObjectMask

    kwargs = {"n_blocks": 2, "gripper_in_goal": True, "lift": 0.1, "hover": 0.12}
    domain = blocks.domain(**kwargs)
    z = blocks.FETCH_TABLE_Z
    achieved = np.array([1.34, 0.75, 0.53, 1.2, 0.8, z, 1.45, 0.6, z])
    goal = np.array([1.1, 0.9, 0.6, 1.3, 0.7, z, 1.3, 0.7, z + 0.05])
    planner, wanted = domain.make_planner(), domain.abstraction.goal(goal)
    plan = planner.plan(domain.abstraction.state(achieved, goal), wanted)
    assert list(plan.actions) == [
        "move_gripper_to_o1", "move_o1_to_target", "lift_from_o1", "move_gripper_to_o2",
        "move_o2_over_o1", "move_o2_on_o1", "lift_from_o2", "move_gripper_to_target",
    ]  # fmt: skip
    over, on = plan.states[5], plan.states[6]
    assert "(above o2 o1)" in over and "(rests o2)" not in over and "(above o2 o1)" not in on
    at_o2 = np.array([1.45, 0.6, z + 0.02, 1.3, 0.7, z, 1.45, 0.6, z])  # o1 put down on its target
    assert planner.plan(domain.abstraction.state(at_o2, goal), wanted).actions[0] == "move_o2_over_o1"
    subgoal = ground_subgoal(domain.layout, domain.by_atom, over, at_o2, goal)
    np.testing.assert_allclose(subgoal[6:], [1.3, 0.7, z + 0.12])  # 12 cm over o1's centre
    np.testing.assert_allclose(subgoal[:3], [1.3, 0.7, z + 0.14])  # the gripper holding it there
    env = PlannerSubgoalWrapper(gym.make("sb3_plan/FetchStack2-v0"), "blocks", domain_kwargs=kwargs)
    mask = SubgoalObjectMask(env, column=0.12, column_from=0.085)
    np.testing.assert_array_equal(mask.attended(at_o2, subgoal), [False, True])  # o1 below stays out of view


def test_a_block_lying_on_a_tower_reads_as_on_it_not_as_held_over_the_block_below():
    import numpy as np

    from sb3_plan.grounding import ground_subgoal

    domain = blocks.domain(n_blocks=3, gripper_in_goal=True, lift=0.1, hover=0.12)
    # o1 lies on o2 on o3, 1.8 cm off centre: as near "over o3" (12 cm up) as "on o2" (found zero-shot)
    achieved = np.array([1.197, 0.659, 0.567, 1.220, 0.659, 0.536, 1.205, 0.649, 0.475, 1.206, 0.665, 0.425])
    goal = np.array([1.1, 0.9, 0.6, 1.206, 0.665, 0.525, 1.206, 0.665, 0.475, 1.206, 0.665, 0.425])
    state = domain.abstraction.state(achieved, goal)
    assert "(rests o1)" in state and "(above o1 o3)" not in state
    plan = domain.make_planner().plan(state, domain.abstraction.goal(goal))
    ground_subgoal(domain.layout, domain.by_atom, plan.next_state, achieved, goal)  # no two places for o1


def test_hover_needs_the_lift_and_must_clear_a_block_on_the_one_below():
    with pytest.raises(ValueError, match="hover needs lift"):
        blocks.domain(n_blocks=2, hover=0.12)
    with pytest.raises(ValueError, match="hover must be more than a block on another's height"):
        blocks.domain(n_blocks=2, lift=0.1, hover=0.07)
    with pytest.raises(ValueError, match="hover needs lift=True"):
        blocks.strips_domain(2, hover=True)


@pytest.mark.parametrize("lift", [0.0, 0.04])
def test_lift_must_clear_the_grasp_point(lift):
    with pytest.raises(ValueError, match="lift must be more than the grasp point's height"):
        blocks.domain(n_blocks=2, lift=lift)


def test_cache_hits_on_a_repeated_state_and_goal():
    cached = CachedPlanner(blocks.domain(n_blocks=2).make_planner())
    first = cached.plan(frozenset(), tower_goal(2))
    second = cached.plan(frozenset(), tower_goal(2))
    assert first is second
    assert (cached.hits, cached.misses) == (1, 1)
    cached.plan(frozenset({"(gripper_at o1)"}), tower_goal(2))
    assert (cached.hits, cached.misses) == (1, 2)


def test_negative_preconditions_compile_to_strips():
    strips = StripsDomain(
        "doors",
        [
            StripsAction("open", add=("(open d)",)),
            StripsAction("close", delete=("(open d)",)),
            StripsAction("pass_closed", neg_pre=("(open d)",), add=("(passed)",)),
        ],
    )
    compiled = strips.compile()
    assert "not (" not in compiled.pddl.split(":precondition")[3].split(":effect")[0]
    planner = PyperplanPlanner(compiled.pddl, complements=compiled.complements)
    assert planner.plan(frozenset(), frozenset({"(passed)"})).actions == ("pass_closed",)
    assert planner.plan(frozenset({"(open d)"}), frozenset({"(passed)"})).actions == ("close", "pass_closed")
    # The complement atom is the planner's business: it never shows in a plan's states.
    plan = planner.plan(frozenset({"(open d)"}), frozenset({"(passed)"}))
    assert all("(not_open d)" not in s for s in plan.states)


def test_unsolvable_goal_gives_no_plan():
    planner = PyperplanPlanner(StripsDomain("t", [StripsAction("a", add=("(p)",))], atoms=["(q)"]).compile().pddl)
    assert planner.plan(frozenset(), frozenset({"(q)"})) is None


def test_node_limit_stops_search():
    planner = blocks.domain(n_blocks=3).make_planner(max_nodes=3)
    with pytest.raises(SearchLimitReached, match="3 nodes"):
        planner.plan(frozenset(), tower_goal(3))


def test_greedy_ff_search_finds_a_valid_plan():
    planner = blocks.domain(n_blocks=3).make_planner(search="gbfs_ff")
    plan = planner.plan(frozenset(), tower_goal(3))
    assert plan.states[-1] >= tower_goal(3)


def test_unknown_search_is_rejected():
    with pytest.raises(ValueError, match="'bfs' or 'gbfs_ff'"):
        blocks.domain(n_blocks=1).make_planner(search="astar")


SLOTS = [Slot("a", ("achieved_goal", 0), ("desired_goal", 0), 0.1)]
PREDS = [Predicate("(q)", "a", lambda s, g: g["a"])]


def test_pddl_syntax_error_names_the_file(tmp_path: Path):
    path = tmp_path / "broken.pddl"
    path.write_text("(define (domain t) (:requirements :strips) (:predicates (q)")
    with pytest.raises(PDDLError, match="broken.pddl.*missing closing parenthesis"):
        PlanningDomain.from_pddl_file(path, SLOTS, PREDS)


def test_negative_precondition_in_a_file_is_explained(tmp_path: Path):
    path = tmp_path / "neg.pddl"
    path.write_text(
        "(define (domain t) (:requirements :strips) (:predicates (p) (q))"
        " (:action a :parameters () :precondition (and (not (p))) :effect (and (q))))"
    )
    with pytest.raises(PDDLError, match="neg.pddl.*StripsDomain"):
        PlanningDomain.from_pddl_file(path, SLOTS, PREDS)


def test_missing_file_is_reported(tmp_path: Path):
    with pytest.raises(PDDLError, match="cannot read PDDL domain file"):
        PlanningDomain.from_pddl_file(tmp_path / "nope.pddl", SLOTS, PREDS)


def test_binding_an_atom_the_domain_lacks_is_reported(tmp_path: Path):
    path = tmp_path / "ok.pddl"
    path.write_text(
        "(define (domain t) (:requirements :strips) (:predicates (p) (q))"
        " (:action a :parameters () :precondition (and) :effect (and (p))))"
    )
    with pytest.raises(PDDLError, match="ok.pddl.*\\['\\(r\\)'\\].*name/arity\\): \\['p/0', 'q/0'\\]"):
        PlanningDomain.from_pddl_file(path, SLOTS, [Predicate("(r)", "a", lambda s, g: g["a"])])


def test_file_domain_with_parameters_plans(tmp_path: Path):
    path = tmp_path / "move.pddl"
    path.write_text(
        "(define (domain move) (:requirements :strips) (:constants a)"
        " (:predicates (at ?x))"
        " (:action go :parameters (?x) :precondition (and) :effect (and (at ?x))))"
    )
    domain = PlanningDomain.from_pddl_file(path, SLOTS, [Predicate("(at a)", "a", lambda s, g: g["a"])])
    assert domain.make_planner().plan(frozenset(), frozenset({"(at a)"})).actions == ("go a",)


def test_time_limit_stops_search():
    planner = blocks.domain(n_blocks=3).make_planner(time_limit=1e-9)
    with pytest.raises(SearchLimitReached, match="time limit"):
        planner.plan(frozenset(), tower_goal(3))


@pytest.mark.parametrize("limits", [{"max_nodes": 0}, {"max_nodes": 2.5}, {"time_limit": 0.0}, {"time_limit": -1}])
def test_search_limits_must_be_positive(limits):
    with pytest.raises(ValueError, match="max_nodes must be an int > 0|time_limit must be > 0"):
        blocks.domain(n_blocks=1).make_planner(**limits)


def test_search_limits_are_not_cached():
    cached = CachedPlanner(blocks.domain(n_blocks=3).make_planner(max_nodes=2))
    for _ in range(2):
        with pytest.raises(SearchLimitReached):
            cached.plan(frozenset(), tower_goal(3))
    assert (cached.hits, cached.misses, len(cached)) == (0, 2, 0)
