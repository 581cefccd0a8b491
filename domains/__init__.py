"""Planning knowledge per task, found by name so YAML files can name a domain.

``make("blocks", n_blocks=2)`` is ``blocks.domain(n_blocks=2)``.
"""

from __future__ import annotations

import importlib

from sb3_plan.domain import PlanningDomain
from sb3_plan.envs import PAIRED_DOMAINS

DOMAINS = {
    "blocks": "sb3_plan.domains.blocks",
    "rooms": "sb3_plan.domains.rooms",
    "tool_use": "sb3_plan.domains.tool_use",
}


def make(name: str, **kwargs) -> PlanningDomain:
    """Build the domain registered as ``name`` with its keyword arguments."""
    if name not in DOMAINS:
        raise KeyError(f"unknown domain {name!r}; known domains: {sorted(DOMAINS)}")
    return importlib.import_module(DOMAINS[name]).domain(**kwargs)


ENV_DOMAINS: dict[str, tuple[str, dict]] = {
    "FetchPickAndPlace-v4": ("blocks", {"n_blocks": 1}),
    **PAIRED_DOMAINS,
}
"""The domain each known env pairs with: ``env_id -> (domain name, kwargs)``."""


def for_env(env_id: str, **overrides) -> PlanningDomain:
    """The domain registered for ``env_id`` (see :data:`ENV_DOMAINS`), its registered arguments
    updated by ``overrides`` (``lift=0.1``)."""
    if env_id not in ENV_DOMAINS:
        raise KeyError(f"no domain is registered for env {env_id!r}; known: {sorted(ENV_DOMAINS)}. Pass a domain")
    name, kwargs = ENV_DOMAINS[env_id]
    return make(name, **{**kwargs, **overrides})
