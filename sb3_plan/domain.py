"""A planning domain: PDDL plus the table that binds its atoms to slots, targets and thresholds."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from sb3_plan.abstraction import Abstraction
from sb3_plan.planning import PDDLError, PyperplanPlanner, StripsDomain
from sb3_plan.planning.pyperplan_planner import SearchName
from sb3_plan.predicates import AnyPredicate, validate_predicates
from sb3_plan.slots import Slot, SlotLayout


@dataclass
class PlanningDomain:
    """Everything the wrapper needs to plan over an env; checked when built.

    Build one with :meth:`from_strips` (a generated domain) or :meth:`from_pddl_file`.
    ``reach_requires_atoms``: whether a (sub)goal counts as reached only while the atoms that hold
    in it hold in the achieved state too (the wrapper's default; right for relational atoms such as
    ``gripper_at oX``, whose targets move with the objects).
    """

    name: str
    slots: Sequence[Slot]
    predicates: Sequence[AnyPredicate]
    pddl: str
    source: str = "<generated domain>"
    complements: Mapping[str, str] = field(default_factory=dict)
    reach_requires_atoms: bool = False

    def __post_init__(self) -> None:
        self.layout = SlotLayout(self.slots)
        self.predicates = list(self.predicates)
        validate_predicates(self.layout, self.predicates)
        self.by_atom = {p.atom: p for p in self.predicates}
        self.abstraction = Abstraction(self.layout, self.predicates)
        # Parse and ground once, now, so a broken domain fails at construction, naming its source.
        self._planner = PyperplanPlanner(self.pddl, self.source, self.complements)
        self._planner.check_atoms(p.atom for p in self.predicates)

    @classmethod
    def from_strips(
        cls,
        strips: StripsDomain,
        slots: Sequence[Slot],
        predicates: Sequence[AnyPredicate],
        reach_requires_atoms: bool = False,
    ) -> PlanningDomain:
        compiled = strips.compile()
        source = f"<generated domain {strips.name}>"
        return cls(strips.name, slots, predicates, compiled.pddl, source, compiled.complements, reach_requires_atoms)

    @classmethod
    def from_pddl_file(
        cls,
        path: str | Path,
        slots: Sequence[Slot],
        predicates: Sequence[AnyPredicate],
        reach_requires_atoms: bool = False,
    ) -> PlanningDomain:
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as err:
            raise PDDLError(f"cannot read PDDL domain file {path}: {err}") from err
        return cls(path.stem, slots, predicates, text, str(path), reach_requires_atoms=reach_requires_atoms)

    def make_planner(
        self, search: SearchName = "bfs", max_nodes: int = 100_000, time_limit: float | None = None
    ) -> PyperplanPlanner:
        """A fresh (uncached) planner over this domain, sharing the task grounded at construction."""
        return self._planner.configured(search, max_nodes, time_limit)
