import numpy as np
import pytest
from gymnasium import spaces

from sb3_plan import PlanningDomain, Predicate, RegionPredicate, Slot, SlotLayout
from sb3_plan.abstraction import Abstraction
from sb3_plan.planning import StripsAction, StripsDomain

STRIPS = StripsDomain("t", [StripsAction("reach", add=("(at a)",))])


def test_slot_rejects_unknown_key_and_bad_threshold():
    with pytest.raises(ValueError, match="key 'obs'"):
        Slot("a", ("obs", 0), None, 0.1)
    with pytest.raises(ValueError, match="threshold must be > 0"):
        Slot("a", ("observation", 0), None, 0.0)


def test_layout_rejects_duplicate_slot_names():
    s = Slot("a", ("observation", 0), None, 0.1)
    with pytest.raises(ValueError, match="repeated: \\['a'\\]"):
        SlotLayout([s, s])


def test_layout_index_out_of_range_names_slot_and_size():
    layout = SlotLayout([Slot("a", ("observation", 4), None, 0.1)])
    space = spaces.Dict(
        {k: spaces.Box(-1, 1, (n,)) for k, n in (("observation", 5), ("achieved_goal", 3), ("desired_goal", 3))}
    )
    with pytest.raises(ValueError, match="slot 'a'.*observation\\[4:7\\].*only 5 values"):
        layout.validate_against(space)


def test_predicate_on_unknown_slot_is_rejected():
    slots = [Slot("a", ("achieved_goal", 0), ("desired_goal", 0), 0.1)]
    with pytest.raises(ValueError, match="unknown slot 'b'; known slots: \\['a'\\]"):
        PlanningDomain.from_strips(STRIPS, slots, [Predicate("(at a)", "b", lambda s, g: g["a"])])


def test_target_reading_unknown_slot_is_rejected():
    slots = [Slot("a", ("achieved_goal", 0), ("desired_goal", 0), 0.1)]
    with pytest.raises(ValueError, match="target reads an unknown slot"):
        PlanningDomain.from_strips(STRIPS, slots, [Predicate("(at a)", "a", lambda s, g: g["zz"])])


def test_wrong_target_shape_is_rejected():
    slots = [Slot("a", ("achieved_goal", 0), ("desired_goal", 0), 0.1)]
    with pytest.raises(ValueError, match="shape \\(B, 3\\).*got \\(2, 2\\)"):
        PlanningDomain.from_strips(STRIPS, slots, [Predicate("(at a)", "a", lambda s, g: g["a"][:, :2])])


def test_truth_is_vectorised_and_matches_single_rows():
    layout = SlotLayout([Slot("a", ("achieved_goal", 0), ("desired_goal", 0), 0.1)])
    preds = [
        Predicate("(at a)", "a", lambda s, g: g["a"]),
        RegionPredicate("(left a)", lambda s, g: s["a"][..., 0] < 0),
    ]
    rng = np.random.default_rng(1)
    achieved, goal = rng.normal(scale=0.1, size=(64, 3)), rng.normal(scale=0.1, size=(64, 3))
    abstraction = Abstraction(layout, preds)
    table = abstraction.truth(achieved, goal)
    assert table.shape == (64, 2)
    for i in range(64):
        atoms = abstraction.state(achieved[i], goal[i])
        assert ("(at a)" in atoms) == table[i, 0]
        assert ("(left a)" in atoms) == table[i, 1]
        assert table[i, 0] == (np.linalg.norm(achieved[i] - goal[i]) < 0.1)


def test_goal_atoms_leave_out_free_slots():
    layout = SlotLayout(
        [Slot("hand", ("observation", 0), None, 0.1), Slot("a", ("achieved_goal", 0), ("desired_goal", 0), 0.1)]
    )
    preds = [Predicate("(hand_at a)", "hand", lambda s, g: s["a"]), Predicate("(at a)", "a", lambda s, g: g["a"])]
    goal = np.zeros(6)  # hand "at" a when read as a state, but the hand is free
    assert Abstraction(layout, preds).goal(goal) == {"(at a)"}


def test_one_atom_per_slot_the_nearest_wins():
    layout = SlotLayout(
        [Slot(n, ("achieved_goal", 3 * i), ("desired_goal", 3 * i), 0.05) for i, n in enumerate(("hand", "b1", "b2"))]
    )
    preds = [Predicate(f"(hand_at {b})", "hand", lambda s, g, b=b: s[b]) for b in ("b1", "b2")]
    # Two blocks 4 cm apart, the hand 1.5 cm from b2: both atoms are within 5 cm, b2 is nearer.
    achieved = np.array([0.025, 0, 0, 0, 0, 0, 0.04, 0, 0])
    assert Abstraction(layout, preds).state(achieved, achieved) == {"(hand_at b2)"}


def test_an_atom_that_shares_its_slot_holds_beside_the_nearest():
    layout = SlotLayout(
        [Slot(n, ("achieved_goal", 3 * i), ("desired_goal", 3 * i), 0.05) for i, n in enumerate(("hand", "b1", "b2"))]
    )
    preds = [Predicate(f"(hand_at {b})", "hand", lambda s, g, b=b: s[b]) for b in ("b1", "b2")]
    low = Predicate("(hand_low)", "hand", lambda s, g: s["hand"] * [1, 1, 0], shares_slot=True)
    achieved = np.array([0.025, 0, 0, 0, 0, 0, 0.04, 0, 0])
    assert Abstraction(layout, [*preds, low]).state(achieved, achieved) == {"(hand_at b2)", "(hand_low)"}
    achieved[2] = 0.1  # raised: still at neither block's height, and no longer low
    assert Abstraction(layout, [*preds, low]).state(achieved, achieved) == set()


def test_an_atom_that_yields_gives_way_to_one_that_shares_its_slot():
    layout = SlotLayout([Slot(n, ("achieved_goal", 3 * i), ("desired_goal", 3 * i), 0.05) for i, n in enumerate("ab")])
    over = Predicate("(a_over_b)", "a", lambda s, g: s["b"] + [0, 0, 0.12], yields=True)
    on = Predicate("(a_on_b)", "a", lambda s, g: s["b"] + [0, 0, 0.05])
    low = Predicate("(a_low)", "a", lambda s, g: s["a"] * [1, 1, 0], shares_slot=True)  # a at z = 0
    abstraction = Abstraction(layout, [over, on, low])
    assert abstraction.state(np.array([0, 0, 0.12, 0, 0, 0]), np.zeros(6)) == {"(a_over_b)"}
    assert abstraction.state(np.array([0, 0, 0.02, 0, 0, -0.1]), np.zeros(6)) == {"(a_low)"}  # over b, but low
