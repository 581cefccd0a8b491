"""Planning knowledge per task, found by name so YAML files can name a domain.

``make("blocks", n_blocks=2)`` is ``blocks.domain(n_blocks=2)``.
"""

from __future__ import annotations

import importlib

from sb3_plan.domain import PlanningDomain

DOMAINS = {"blocks": "sb3_plan.domains.blocks"}


def make(name: str, **kwargs) -> PlanningDomain:
    """Build the domain registered as ``name`` with its keyword arguments."""
    if name not in DOMAINS:
        raise KeyError(f"unknown domain {name!r}; known domains: {sorted(DOMAINS)}")
    return importlib.import_module(DOMAINS[name]).domain(**kwargs)
