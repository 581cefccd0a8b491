"""Generate plain STRIPS PDDL from grounded actions, compiling negative preconditions away.

pyperplan accepts STRIPS only. A domain generator writes each action already grounded (the
paper's ``forall`` effects become a loop in Python) and may use negative preconditions; for every
atom ``(p x)`` used negatively the compiled domain carries a complement atom ``(not_p x)`` that
each action keeps in step: adding ``(p x)`` deletes ``(not_p x)`` and deleting it adds it back.
The planner adds the complements of the false atoms to each start state.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass


def atom_parts(atom: str) -> tuple[str, tuple[str, ...]]:
    """``"(on o1 o2)" -> ("on", ("o1", "o2"))``."""
    text = atom.strip()
    if not (text.startswith("(") and text.endswith(")")) or not text[1:-1].split():
        raise ValueError(f"an atom is written '(predicate arg ...)', got {atom!r}")
    name, *args = text[1:-1].split()
    return name, tuple(args)


def complement_of(atom: str) -> str:
    name, args = atom_parts(atom)
    return "(" + " ".join((f"not_{name}", *args)) + ")"


@dataclass(frozen=True)
class StripsAction:
    """A grounded action. ``neg_pre`` lists atoms that must be false for it to apply."""

    name: str
    pre: tuple[str, ...] = ()
    add: tuple[str, ...] = ()
    delete: tuple[str, ...] = ()
    neg_pre: tuple[str, ...] = ()


@dataclass(frozen=True)
class CompiledDomain:
    pddl: str
    complements: dict[str, str]
    """Atom -> its complement atom, for every atom that a precondition negates."""


class StripsDomain:
    """A named set of grounded actions over declared atoms."""

    def __init__(self, name: str, actions: Sequence[StripsAction], atoms: Iterable[str] = ()):
        self.name = name
        self.actions = tuple(actions)
        names = [a.name for a in self.actions]
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise ValueError(f"action names must be unique; repeated: {repeated}")
        declared = set(atoms)
        for a in self.actions:
            declared |= set(a.pre) | set(a.add) | set(a.delete) | set(a.neg_pre)
        self.atoms = tuple(sorted(declared))

    def compile(self) -> CompiledDomain:
        negated = sorted({atom for a in self.actions for atom in a.neg_pre})
        complements = {atom: complement_of(atom) for atom in negated}
        actions = [self._compile_action(a, complements) for a in self.actions]
        atoms = set(self.atoms) | set(complements.values())
        arity: dict[str, int] = {}
        constants: set[str] = set()
        for atom in atoms:
            pred, args = atom_parts(atom)
            if arity.setdefault(pred, len(args)) != len(args):
                raise ValueError(f"predicate {pred!r} is used with {arity[pred]} and {len(args)} arguments")
            constants.update(args)
        predicates = " ".join(
            "(" + " ".join((p, *(f"?a{i}" for i in range(n)))) + ")" for p, n in sorted(arity.items())
        )
        lines = [f"(define (domain {self.name})", "  (:requirements :strips)"]
        if constants:
            lines.append(f"  (:constants {' '.join(sorted(constants))})")
        lines.append(f"  (:predicates {predicates})")
        lines += [self._action_pddl(a) for a in actions]
        lines.append(")")
        return CompiledDomain("\n".join(lines) + "\n", complements)

    @staticmethod
    def _compile_action(action: StripsAction, complements: dict[str, str]) -> StripsAction:
        pre = list(action.pre) + [complements[a] for a in action.neg_pre]
        add = set(action.add)
        delete = set(action.delete) - add
        extra_add = {complements[a] for a in delete if a in complements}
        extra_del = {complements[a] for a in add if a in complements}
        return StripsAction(
            action.name,
            pre=tuple(pre),
            add=tuple(sorted(add | extra_add)),
            delete=tuple(sorted(delete | extra_del)),
        )

    @staticmethod
    def _action_pddl(action: StripsAction) -> str:
        effects = list(action.add) + [f"(not {a})" for a in action.delete]
        return (
            f"  (:action {action.name}\n"
            f"    :parameters ()\n"
            f"    :precondition (and {' '.join(action.pre)})\n"
            f"    :effect (and {' '.join(effects)}))"
        )
