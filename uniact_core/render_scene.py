"""The MuJoCo scene renders are drawn from: the physics model of :mod:`uniact_core.g1_model` with the
G1's real meshes bolted on (:mod:`uniact_core.g1_meshes`), a floor, a sky and a shadow-casting sun.

Only pictures use it. The bodies, joints and inertias are the physics model's, untouched (its MJCF
text is the starting point); the meshes are visual-only geoms (``contype=conaffinity=0``) and the
collision shapes move to geom group 3, which the renderer hides. So ``qpos`` means the same here as
in every tracker, and a rendered frame is exactly the pose the physics saw.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import lru_cache

import mujoco

#: Geom group of the collision primitives in the render scene (hidden); meshes are in group 1.
COLLISION_GROUP = 3
MESH_GROUP = 1


@lru_cache(maxsize=2)
def _scene(wheel: str | None) -> tuple[str, dict[str, bytes]]:
    from uniact_core.g1_meshes import mesh_stl, visual_geoms
    from uniact_core.g1_model import mjcf

    root = ET.fromstring(mjcf(scene=False))
    # Shadows need a sharp map over the few metres around the robot; the headlight only fills in.
    visual = ET.SubElement(root, "visual")
    ET.SubElement(visual, "quality", shadowsize="2048", offsamples="2")
    ET.SubElement(visual, "map", znear="0.01", zfar="60", shadowclip="3", shadowscale="0.6", haze="0.2")
    ET.SubElement(visual, "headlight", ambient="0.35 0.35 0.38", diffuse="0.35 0.35 0.35", specular="0.1 0.1 0.1")
    ET.SubElement(visual, "rgba", haze="0.78 0.82 0.88 1")
    asset = ET.SubElement(root, "asset")
    ET.SubElement(asset, "texture", name="sky", type="skybox", builtin="gradient", rgb1="0.78 0.84 0.92",
                  rgb2="0.35 0.45 0.58", width="256", height="256")  # fmt: skip
    ET.SubElement(asset, "texture", name="grid", type="2d", builtin="checker", rgb1="0.82 0.82 0.80",
                  rgb2="0.70 0.71 0.70", width="512", height="512", mark="edge", markrgb="0.55 0.56 0.56")  # fmt: skip
    ET.SubElement(asset, "material", name="grid", texture="grid", texrepeat="2 2", texuniform="true", reflectance="0.05")
    ET.SubElement(asset, "material", name="shell", specular="0.4", shininess="0.5")
    geoms = visual_geoms(wheel)
    assets: dict[str, bytes] = {}
    for geom in geoms:
        file = geom.mesh.lower()[:-4] + ".stl"  # MuJoCo picks the decoder by a lower-case extension
        if file not in assets:
            assets[file] = mesh_stl(geom.mesh, wheel)
            ET.SubElement(asset, "mesh", name=file[:-4], file=file)
    world = root.find("worldbody")
    ET.SubElement(world, "geom", name="floor", type="plane", size="0 0 0.05", material="grid")
    bodies = {body.get("name"): body for body in world.iter("body")}
    for body in bodies.values():
        for collision in body.findall("geom"):
            collision.set("group", str(COLLISION_GROUP))
    # The sun rides with the robot (trackcom keeps its direction fixed in the world), so the
    # shadow map stays centred on it however far it walks.
    ET.SubElement(bodies["pelvis"], "light", name="sun", mode="trackcom", directional="true", castshadow="true",
                  pos="1.2 -0.8 4", dir="-0.3 0.2 -1", diffuse="0.75 0.75 0.72", specular="0.2 0.2 0.2")  # fmt: skip
    for i, geom in enumerate(geoms):
        ET.SubElement(bodies[geom.body], "geom", name=f"{geom.body}_shell{i}", type="mesh", mesh=geom.mesh.lower()[:-4],
                      pos=" ".join(map(repr, geom.pos)), quat=" ".join(map(repr, geom.quat)),
                      rgba=" ".join(map(str, geom.rgba)), material="shell", contype="0", conaffinity="0",
                      group=str(MESH_GROUP))  # fmt: skip
    return ET.tostring(root, encoding="unicode"), assets


def render_model(wheel: str | None = None) -> mujoco.MjModel:
    """The G1 with its meshes, a floor and a sun (meshes from the cached wheel,
    :func:`uniact_core.g1_meshes.installed_wheel`)."""
    xml, assets = _scene(wheel)
    return mujoco.MjModel.from_xml_string(xml, assets)


def scene_option() -> mujoco.MjvOption:
    """Visualisation flags: meshes shown, collision primitives hidden."""
    option = mujoco.MjvOption()
    option.geomgroup[COLLISION_GROUP] = 0
    return option
