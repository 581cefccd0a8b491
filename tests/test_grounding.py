import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sb3_plan import GroundingError, Predicate, Slot, SlotLayout
from sb3_plan.domains import blocks
from sb3_plan.grounding import ground_subgoal

DOMAINS = {
    (n, g, lift, hover): blocks.domain(n_blocks=n, gripper_in_goal=g, lift=lift, hover=hover)
    for n in (1, 2, 3)
    for g in (False, True)
    for lift, hover in ((None, None), (0.1, None), (0.1, 0.12))
}
PLANNERS = {key: d.make_planner() for key, d in DOMAINS.items()}


@st.composite
def scenes(draw):
    """A blocks scene: random block positions, some stacked, the gripper maybe at a block (holding it
    up in the air, as after a failed carry); a tower goal; the paper's domain, the lift's, or the
    lift's with the hover over a block before a block is put on it."""
    n = draw(st.integers(1, 3))
    gripper_in_goal = draw(st.booleans())
    lift, hover = draw(st.sampled_from([(None, None), (0.1, None), (0.1, 0.12)]))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    table = blocks.FETCH_TABLE_Z
    pos = np.empty((n, 3))
    clear = []  # blocks with nothing on top; blocks never overlap, as in the env (>= 0.1 m apart)
    for i in range(n):
        if clear and rng.random() < 0.4:
            under = clear.pop(rng.integers(0, len(clear)))
            pos[i] = pos[under] + blocks.BLOCK_HEIGHT
        else:
            while True:
                pos[i] = [rng.uniform(1.1, 1.5), rng.uniform(0.5, 0.9), table]
                if all(np.linalg.norm(pos[i, :2] - pos[j, :2]) >= 0.1 for j in range(i) if pos[j, 2] == table):
                    break
        clear.append(i)
    gripper = rng.uniform([1.1, 0.5, 0.45], [1.5, 0.9, 0.7])
    if rng.random() < 0.5:
        # with the lift the gripper is at a block with nothing on it: over one under a tower it is inside the tower
        held = rng.integers(0, n) if lift is None and rng.random() < 0.5 else clear[rng.integers(0, len(clear))]
        if held in clear and rng.random() < 0.5:
            pos[held, 2] += rng.uniform(0.03, 0.1)
        gripper = pos[held] + blocks.GRIP_OFFSET
    order = rng.permutation(n)
    base = np.array([rng.uniform(1.1, 1.5), rng.uniform(0.5, 0.9), table])
    goal_pos = np.empty_like(pos)
    for level, block in enumerate(order):
        goal_pos[block] = base + level * blocks.BLOCK_HEIGHT
    gripper_goal = base + np.array([0.15, 0.0, 0.2])
    achieved = np.concatenate([gripper, pos.ravel()])
    final = np.concatenate([gripper_goal if gripper_in_goal else gripper, goal_pos.ravel()])
    return (n, gripper_in_goal, lift, hover), achieved, final


@settings(max_examples=150, deadline=None, derandomize=True)
@given(scenes())
def test_each_plan_state_grounds_from_the_subgoal_before_it(scene):
    """The wrapper grounds the plan's next state from the state it is in; an agent that reaches each
    subgoal is in that subgoal's state when it grounds the next one."""
    assert_every_plan_state_grounds(scene)


def test_a_later_plan_state_grounds_once_the_blocks_before_it_have_moved():
    """Found by the property test above (session 33), which then grounded every plan state from the
    start: o2 on o1, o1 at its target, the tower o3, o1, o2. Grounded from the start, the state with
    o1 over o3 keeps o2 where it began, on o3's target, and (above o1 o3) does not hold; grounded
    from the subgoals before it, o2 has moved off first."""
    key, achieved, final = (3, False, 0.1, 0.12), np.array(
        [1.39042213, 0.77564512, 0.60512036, 1.13551821, 0.57076664, 0.42469975,
         1.13551821, 0.57076664, 0.47469975, 1.44150281, 0.61886085, 0.42469975]
    ), np.array(
        [1.39042213, 0.77564512, 0.60512036, 1.12053039, 0.58391089, 0.47469975,
         1.12053039, 0.58391089, 0.52469975, 1.12053039, 0.58391089, 0.42469975]
    )  # fmt: skip
    assert_every_plan_state_grounds((key, achieved, final))
    domain, planner = DOMAINS[key], PLANNERS[key]
    plan = planner.plan(domain.abstraction.state(achieved, final), domain.abstraction.goal(final))
    over = next(s for s in plan.states if "(above o1 o3)" in s)
    from_start = domain.abstraction.state(ground_subgoal(domain.layout, domain.by_atom, over, achieved, final), final)
    assert "(above o1 o3)" not in from_start


def assert_every_plan_state_grounds(scene) -> None:
    """Ground each state of the plan from the subgoal before it (the first from the scene) and check
    that every atom it binds holds there."""
    key, achieved, final = scene
    domain, planner = DOMAINS[key], PLANNERS[key]
    state = domain.abstraction.state(achieved, final)
    goal = domain.abstraction.goal(final)
    plan = planner.plan(state, goal)
    assert plan is not None
    current = achieved
    for sub_state in plan.states[1:]:
        subgoal = ground_subgoal(domain.layout, domain.by_atom, sub_state, current, final)
        holds = domain.abstraction.state(subgoal, final)
        bound = {a for a in sub_state if a in domain.by_atom}
        assert bound <= holds, f"atoms {sorted(bound - holds)} of {sorted(sub_state)} do not hold in their subgoal"
        current = subgoal


@settings(max_examples=50, deadline=None)
@given(scenes())
def test_slots_no_atom_sets_keep_their_current_value(scene):
    key, achieved, final = scene
    domain = DOMAINS[key]
    subgoal = ground_subgoal(domain.layout, domain.by_atom, {"(gripper_at o1)"}, achieved, final)
    np.testing.assert_array_equal(subgoal[3:], achieved[3:])
    np.testing.assert_allclose(subgoal[:3], achieved[3:6] + blocks.GRIP_OFFSET)


def test_dependent_targets_settle_in_any_order():
    domain = DOMAINS[(2, True, None, None)]
    achieved = np.array([1.0, 0.5, 0.6, 1.2, 0.7, 0.42, 1.3, 0.6, 0.42])
    final = np.array([1.4, 0.9, 0.6, 1.3, 0.8, 0.42, 1.3, 0.8, 0.47])
    atoms = {"(at_target o1)", "(on o2 o1)", "(gripper_at o2)"}
    subgoal = ground_subgoal(domain.layout, domain.by_atom, atoms, achieved, final)
    np.testing.assert_allclose(subgoal[3:6], [1.3, 0.8, blocks.FETCH_TABLE_Z])
    np.testing.assert_allclose(subgoal[6:9], subgoal[3:6] + blocks.BLOCK_HEIGHT)
    np.testing.assert_allclose(subgoal[0:3], subgoal[6:9] + blocks.GRIP_OFFSET)


def test_conflicting_targets_raise_naming_the_predicates():
    layout = SlotLayout([Slot("a", ("achieved_goal", 0), ("desired_goal", 0), 0.1)])
    preds = {
        "(left)": Predicate("(left)", "a", lambda s, g: np.zeros_like(s["a"]) - 1),
        "(right)": Predicate("(right)", "a", lambda s, g: np.zeros_like(s["a"]) + 1),
    }
    with pytest.raises(GroundingError, match="still moving: \\['\\(left\\)', '\\(right\\)'\\]"):
        ground_subgoal(layout, preds, {"(left)", "(right)"}, np.zeros(3), np.zeros(3))


def test_cyclic_targets_raise():
    layout = SlotLayout(
        [
            Slot("a", ("achieved_goal", 0), ("desired_goal", 0), 0.1),
            Slot("b", ("achieved_goal", 3), ("desired_goal", 3), 0.1),
        ]
    )
    preds = {
        "(a_above_b)": Predicate("(a_above_b)", "a", lambda s, g: s["b"] + [0, 0, 1]),
        "(b_above_a)": Predicate("(b_above_a)", "b", lambda s, g: s["a"] + [0, 0, 1]),
    }
    with pytest.raises(GroundingError, match="a_above_b.*b_above_a"):
        ground_subgoal(layout, preds, set(preds), np.zeros(6), np.zeros(6))


def test_the_planner_does_not_move_a_block_from_under_another():
    """Found by the property test above: o2 on o1, o3 on o2, o1's spot within the threshold of the
    tower's base; the plan moves o1 onto o3 while o2 sits on o1, through a state with a cycle of on atoms."""
    domain = DOMAINS[(3, False, None, None)]
    achieved = np.array([1.154, 0.5317, 0.4447, 1.154, 0.5317, 0.4247, 1.154, 0.5317, 0.4747, 1.154, 0.5317, 0.5247])
    final = np.array([1.154, 0.5317, 0.4447, 1.1475, 0.5203, 0.5247, 1.1475, 0.5203, 0.4247, 1.1475, 0.5203, 0.4747])
    plan = PLANNERS[(3, False, None, None)].plan(
        domain.abstraction.state(achieved, final), domain.abstraction.goal(final)
    )
    for state in plan.states:
        assert not {"(on o1 o3)", "(on o2 o1)", "(on o3 o2)"} <= state
