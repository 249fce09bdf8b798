"""coal (the independent distance oracle of the tests) shapes for the bridge's geometry."""

import coal
import numpy as np


def coal_capsule(a, b, radius):
    """A coal capsule between the axis end points ``a``, ``b`` (m) and its placement.

    coal's capsule lies along its local z axis, centred at the origin; the rotation takes z to
    the direction a -> b (Rodrigues' formula; a half turn about x when they are opposite).
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    axis = b - a
    length = np.linalg.norm(axis)
    u = axis / length
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, u)
    s, c = np.linalg.norm(v), float(z @ u)
    if s < 1e-12:
        R = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        k = v / s
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        R = np.eye(3) + s * K + (1 - c) * K @ K
    tf = coal.Transform3s()
    tf.setRotation(R)
    tf.setTranslation(0.5 * (a + b))
    return coal.Capsule(radius, length), tf


def coal_convex(vertices, triangles):
    """A coal convex polytope from a triangle mesh (world-frame vertices in m): place it with
    the identity transform."""
    model = coal.BVHModelOBBRSS()
    model.beginModel(len(triangles), len(vertices))
    model.addVertices(np.asarray(vertices, float))
    model.addTriangles(np.asarray(triangles))
    model.endModel()
    model.buildConvexRepresentation(False)
    return model.convex
