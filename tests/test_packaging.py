"""Every package folder of the source tree is installed, under the sb3_plan namespace."""

from pathlib import Path

import tomllib

ROOT = Path(__file__).parents[1]


def test_every_package_folder_is_listed_in_pyproject():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(config["packages"])
    mapping = config["package-dir"]
    found = set()
    for prefix, folder in mapping.items():
        for init in (ROOT / folder).rglob("__init__.py"):
            rel = init.parent.relative_to(ROOT / folder)
            found.add(".".join([prefix, *rel.parts]))
    assert found == listed, f"missing from pyproject: {sorted(found - listed)}; stale: {sorted(listed - found)}"


def test_wrappers_and_domains_import_under_the_namespace():
    import sb3_plan.domains.blocks
    import sb3_plan.wrappers

    assert sb3_plan.wrappers.PlannerSubgoalWrapper.__module__ == "sb3_plan.wrappers.planner_subgoal"
    assert Path(sb3_plan.domains.blocks.__file__).parent.parent.name == "domains"
