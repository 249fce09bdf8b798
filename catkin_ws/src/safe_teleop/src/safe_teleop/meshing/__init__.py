"""Obstacle meshing: the points of one segmented object -> a conservative convex mesh.

Entry point::

    from safe_teleop.meshing import mesh_object, MesherParams
    result = mesh_object(points_camera, T_world_camera, MesherParams(), pipeline="fast")
    result.vertices_world, result.triangles, result.stats

No rospy here; the ROS node is ``safe_teleop.nodes.mesher_node``. Guide: docs/meshing.md.
"""

from safe_teleop.errors import BadInput
from safe_teleop.meshing.api import DEFAULT_PIPELINE, mesh_object, mesh_views
from safe_teleop.meshing.params import PIPELINES, MesherParams
from safe_teleop.meshing.result import MeshResult

__all__ = ["BadInput", "DEFAULT_PIPELINE", "MeshResult", "MesherParams", "PIPELINES",
           "mesh_object", "mesh_views"]
