"""Model XML for Fetch tasks built on gymnasium-robotics' robot assets (reused, not copied).

The XML names the robot's files by absolute path inside the installed gymnasium-robotics, and is
written once per content to a cache folder, since MuJoCo loads models from files.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

import gymnasium_robotics

ASSETS = Path(gymnasium_robotics.__file__).parent / "envs" / "assets"

HEADER = f"""<?xml version="1.0" encoding="utf-8"?>
<mujoco>
  <compiler angle="radian" coordinate="local" meshdir="{ASSETS / "stls" / "fetch"}" texturedir="{ASSETS / "textures"}"/>
  <option timestep="0.002"><flag warmstart="enable"/></option>
  <include file="{ASSETS / "fetch" / "shared.xml"}"/>
"""

ROBOT = f'<include file="{ASSETS / "fetch" / "robot.xml"}"/>'


def table(center_x: float = 1.3, half_x: float = 0.25, half_y: float = 0.35) -> str:
    """Floor, light and a table 0.4 m high (gymnasium-robotics' Fetch table by default)."""
    return f"""
    <geom name="floor0" pos="0.8 0.75 0" size="1.2 0.9 1" type="plane" condim="3" material="floor_mat"/>
    <body name="floor0" pos="0.8 0.75 0"/>
    <body pos="{center_x} 0.75 0.2" name="table0">
      <geom size="{half_x} {half_y} 0.2" type="box" mass="2000" material="table_mat"/>
    </body>
    <light directional="true" ambient="0.2 0.2 0.2" diffuse="0.8 0.8 0.8" specular="0.3 0.3 0.3" castshadow="false" pos="0 0 4" dir="0 0 -1" name="light0"/>
"""


FINGER_ACTUATORS = """
  <actuator>
    <position ctrllimited="true" ctrlrange="0 0.2" joint="robot0:l_gripper_finger_joint" kp="30000" name="robot0:l_gripper_finger_joint" user="1"/>
    <position ctrllimited="true" ctrlrange="0 0.2" joint="robot0:r_gripper_finger_joint" kp="30000" name="robot0:r_gripper_finger_joint" user="1"/>
  </actuator>
"""

COLOURS = ["0.85 0.2 0.2 1", "0.2 0.6 0.9 1", "0.25 0.75 0.3 1", "0.9 0.75 0.2 1", "0.6 0.3 0.8 1"]


def marker_sites(names: list[str], prefix: str, alpha: float, size: float = 0.02) -> str:
    """Invisible-to-physics spheres that show a goal (alpha 0.5) or subgoal (alpha 0.25) per slot."""
    sites = []
    for i, name in enumerate(names):
        rgba = COLOURS[i % len(COLOURS)].rsplit(" ", 1)[0] + f" {alpha}"
        sites.append(f'<site name="{prefix}:{name}" pos="0 0 -1" size="{size}" rgba="{rgba}" type="sphere"/>')
    return "\n    ".join(sites)


def model_file(body: str, name: str, table_xml: str | None = None) -> str:
    """Write the full model XML (header + table + worldbody ``body`` + finger actuators); return its path."""
    xml = (
        HEADER
        + "  <worldbody>\n"
        + ROBOT
        + "\n"
        + (table_xml or table())
        + body
        + "\n  </worldbody>\n"
        + FINGER_ACTUATORS
        + "</mujoco>\n"
    )
    digest = hashlib.sha1(xml.encode()).hexdigest()[:12]
    folder = Path(tempfile.gettempdir()) / "sb3_plan_models"
    folder.mkdir(exist_ok=True)
    path = folder / f"{name}-{digest}.xml"
    if not path.exists():
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        tmp.write_text(xml)
        tmp.replace(path)  # atomic: SubprocVecEnv workers may write at once
    return str(path)
