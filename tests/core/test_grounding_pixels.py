"""The pixels backend (no weights): plane, segments, colour names, shapes, phrase matching."""

import numpy as np
import pytest

from safe_teleop.grounding import GroundingParams, ground, make_backend
from safe_teleop.grounding.pixels import colors
from safe_teleop.grounding.pixels.match import MatchParams, decide, parse_query
from safe_teleop.grounding.pixels.plane import fit_plane
from safe_teleop.grounding.pixels.segments import SegmentParams, segment_objects
from safe_teleop_eval.grounding.synthetic_scene import render_scene


@pytest.fixture(scope="module")
def frame():
    return render_scene()


@pytest.fixture(scope="module")
def backend():
    return make_backend(GroundingParams(backend="pixels"))


def table_cloud(h=120, w=160, f=140.0, tilt=0.8, height=0.6):
    """An organized cloud of a camera ``height`` m above a plane, pitched down by ``tilt`` rad."""
    v, u = np.mgrid[0:h, 0:w].astype(np.float64)
    rays = np.stack([(u - w / 2) / f, (v - h / 2) / f, np.ones_like(u)], axis=-1)
    # camera optical frame: plane normal towards the camera is -y rotated by the tilt
    n = np.array([0.0, -np.cos(tilt), -np.sin(tilt)])
    t = height / -(rays @ n)
    cloud = rays * t[..., None]
    cloud[t <= 0] = np.nan
    return cloud.astype(np.float32), n


@pytest.mark.parametrize("name,rgb", [("red", (220, 30, 30)), ("yellow", (240, 210, 20)),
                                      ("blue", (25, 60, 215)), ("white", (240, 240, 235)),
                                      ("orange", (245, 130, 20)), ("brown", (128, 76, 30)),
                                      ("green", (60, 170, 50)), ("purple", (128, 40, 150))])
def test_colour_names_and_shading(name, rgb):
    lab = colors.rgb_to_lab(np.array([rgb], dtype=np.uint8))
    d = colors.name_distances(colors.segment_feature(np.repeat(lab, 5, axis=0)))
    assert min(d, key=d.get) == name
    # a shaded face (linear RGB x 0.5) keeps its chromaticity
    lin = (np.array(rgb) / 255.0) ** 2.2 * 0.5
    dark = np.round(255 * lin ** (1 / 2.2)).astype(np.uint8)
    c0 = colors.chromaticity(lab)[0]
    c1 = colors.chromaticity(colors.rgb_to_lab(dark[None, :]))[0]
    assert np.linalg.norm(c0 - c1) < 8.0
    fast = colors.rgb_to_lab_fast(np.array([rgb], dtype=np.uint8))
    assert np.abs(fast - lab).max() < 2.5


def test_plane_on_a_tilted_table():
    cloud, n = table_cloud()
    valid = np.isfinite(cloud).all(axis=2)
    plane = fit_plane(cloud, valid)
    assert plane is not None
    assert abs(float(plane.normal @ n)) > 0.999 and abs(plane.d - 0.6) < 0.005
    assert plane.height(np.zeros(3)) > 0   # the camera is above it
    assert fit_plane(np.full_like(cloud, np.nan), np.zeros(valid.shape, bool)) is None


def _put_box(cloud, rgb, n, rows, cols, lift, colour):
    cloud[rows, cols] = cloud[rows, cols] + lift * n
    rgb[rows, cols] = colour


def test_touching_boxes_split_by_colour_and_by_depth():
    cloud, n = table_cloud()
    rgb = np.full(cloud.shape, 140, dtype=np.uint8)
    _put_box(cloud, rgb, n, slice(50, 70), slice(40, 60), 0.05, (220, 30, 30))
    _put_box(cloud, rgb, n, slice(50, 70), slice(60, 80), 0.05, (30, 60, 220))   # touching
    _put_box(cloud, rgb, n, slice(50, 70), slice(100, 110), 0.05, (30, 60, 220))
    _put_box(cloud, rgb, n, slice(50, 70), slice(110, 120), 0.12, (30, 60, 220))  # depth step
    valid = np.isfinite(cloud).all(axis=2)
    plane = fit_plane(cloud, valid)
    segs, _ = segment_objects(rgb, cloud, valid, plane, SegmentParams(min_pixels=40))
    sizes = sorted(len(s.pixels) for s in segs)
    assert sizes == [200, 200, 400, 400], sizes


def test_describes_the_rendered_scene(frame, backend):
    view = backend.view(frame.rgb, frame.cloud)
    got = sorted((d.colour, d.shape) for d in view.descriptions)
    assert got == [("blue", "sphere"), ("red", "cylinder"), ("yellow", "box")]
    cyl = next(d for d in view.descriptions if d.shape == "cylinder")
    # ketchup: radius 0.04 m, 0.2 m tall (synthetic_scene), tall attribute
    assert abs(cyl.height_m - 0.2) < 0.015 and abs(cyl.width_m - 0.08) < 0.015
    assert "tall" in cyl.attributes
    ball = next(d for d in view.descriptions if d.shape == "sphere")
    box = next(d for d in view.descriptions if d.shape == "box")
    assert ball.centre[0] > 0.15 > -0.15 > box.centre[0]    # ball on the left, box on the right


def test_phrases_ground_to_the_right_object(frame, backend):
    phrases = ["the red sauce bottle", "yellow box", "the blue ball", "the tall red bottle",
               "the object on the right", "the nearest object",
               "the thing between the yellow box and the blue ball"]
    result = ground(frame.rgb, frame.cloud, phrases, backend)
    assert result.backend == "pixels"
    labels = {d.phrase: d.label for d in result.detections}
    assert labels["the red sauce bottle"].startswith("pixels:red cylinder")
    assert labels["yellow box"].startswith("pixels:yellow box")
    assert labels["the blue ball"].startswith("pixels:blue sphere")
    assert labels["the tall red bottle"].startswith("pixels:red cylinder")
    assert labels["the object on the right"].startswith("pixels:yellow box")
    assert labels["the thing between the yellow box and the blue ball"].startswith(
        "pixels:red cylinder")
    ids = frame.segmentation
    for det in result.detections:
        body = np.bincount(ids[det.mask][ids[det.mask] >= 0]).argmax()
        truth = ids == body
        iou = (truth & det.mask).sum() / float((truth | det.mask).sum())
        assert iou > 0.9, (det.phrase, iou)
        assert det.points.shape[0] == np.isfinite(frame.cloud[det.mask]).all(axis=1).sum()


def test_known_objects_help_and_unknown_words_are_not_guessed(frame, backend):
    known = [{"name": "ketchup", "description": "red sauce bottle"},
             {"name": "ball", "description": "ball", "shape": "sphere", "color": [0, 0, 1, 1]}]
    result = ground(frame.rgb, frame.cloud, ["ketchup", "ball", "mustard"], backend,
                    objects=known)
    labels = {d.phrase: d.label for d in result.detections}
    assert labels["ketchup"].startswith("pixels:red cylinder")
    assert labels["ball"].startswith("pixels:blue sphere")
    assert result.not_found == ["mustard"]
    assert any("mustard" in n and "not known" in n for n in result.notes)
    result = ground(frame.rgb, frame.cloud, ["the blue elephant"], backend)
    assert result.not_found == ["the blue elephant"]       # not the blue ball


def test_ties_and_weak_fits_are_reasons_not_guesses(frame, backend):
    result = ground(frame.rgb, frame.cloud, ["the green mug", "the ball on the left",
                                             "the wooden table", "the object"], backend)
    assert result.detections == []
    notes = " ".join(result.notes)
    assert "nothing fits 'the green mug'" in notes
    assert "only one segment fits" in notes           # a comparison needs two
    assert "support surface" in notes
    view = backend.view(frame.rgb, frame.cloud)
    # two objects fit "the thing" alike: ambiguous
    d = decide("the thing", view.descriptions, MatchParams())
    assert d.index is None


def test_parse_query():
    q = parse_query("the tall yellow bottle")
    assert q.colours == ["yellow"] and q.shape == "cylinder" and q.relation == "tallest"
    q = parse_query("the orange")
    assert q.colours == ["orange"] and q.shape == "sphere"
    q = parse_query("the orange box on the left")
    assert q.colours == ["orange"] and q.shape == "box" and q.relation == "left"
    q = parse_query("the grey can between the mug and the crate")
    assert q.colours == ["gray"] and q.shape == "cylinder" and q.relation == "between"
    assert q.between == ("the mug", "the crate")
    q = parse_query("the tea", [{"name": "tea", "description": "brown tea box"}])
    assert q.known == "tea" and q.colours == ["brown"] and q.shape == "box"


def test_bad_frames_are_reported(backend):
    rgb = np.zeros((40, 50, 3), np.uint8)
    cloud = np.full((40, 50, 3), np.nan, np.float32)
    result = ground(rgb, cloud, ["red box"], backend)
    assert result.not_found == ["red box"] and "no support plane" in result.notes[0]
    with pytest.raises(Exception, match="organized cloud"):
        backend.detect(rgb, ["red box"])


def test_eval_set_smoke(backend):
    """The first two scenes of the frozen evaluation set run end to end (figures: the bench)."""
    from safe_teleop.benchmarks.ground_eval import evaluate

    res = evaluate("eval", backend, scenes=2)
    assert res["cases"] > 20 and res["all"]["error"] == 0
    assert res["all"]["wrong_fraction"] <= 0.05
    assert res["by_kind"]["description"]["right_fraction"] >= 0.8


def test_large_frame_with_only_off_grid_pixels_above_the_plane(backend):
    """Frames over 100k px build the graph on every 2nd pixel; a few pixels above the plane on
    odd rows only (a sliver at the border, as in one evaluation scene) must not crash."""
    cloud, n = table_cloud(h=400, w=320, f=300.0)
    rgb = np.full(cloud.shape, 140, dtype=np.uint8)
    _put_box(cloud, rgb, n, slice(201, 202), slice(100, 140), 0.05, (220, 30, 30))
    result = ground(rgb, cloud, ["the red box"], backend)
    assert result.not_found == ["the red box"]


def _desc(index, colour, shape, left, away, **kw):
    """A hand-made Description (the matcher's input): colour distances put ``colour`` nearest."""
    from safe_teleop.grounding.pixels.describe import Description

    dist = {c: 30.0 for c in ("red", "orange", "yellow", "green", "blue", "purple", "pink",
                              "brown", "white", "gray", "black")}
    dist[colour] = 2.0
    scores = {"box": 0.0, "cylinder": 0.0, "sphere": 0.0}
    scores[shape] = 1.0
    fields = dict(index=index, pixels=1000, colour=colour, colour_distances=dist,
                  lab=(50.0, 0.0, 0.0), shape=shape, shape_scores=scores, height_m=0.1,
                  length_m=0.06, width_m=0.06, volume_m3=3e-4, elongation=1.7,
                  centre=(left, away), distance_m=float(np.hypot(left, away)))
    fields.update(kw)
    return Description(**fields)


def test_a_segment_of_unseen_shape_never_wins_a_relation_and_blocks_it():
    """A cut-off strip of a cylinder reads as a box face: its shape is unknown
    (``shape_sure`` False). It may be a member of any shape group, so it cannot win 'the box on
    the left' and, lying farther left, it makes the sure box's answer unsafe."""
    sure_box = _desc(0, "yellow", "box", 0.0, 0.5)
    strip = _desc(1, "red", "box", 0.3, 0.5, truncated=True, border=True, shape_sure=False,
                  occluded_fraction=0.5)
    p = MatchParams()
    d = decide("the box on the left", [sure_box, strip], p)
    assert d.index is None and "shape is not seen" in d.reason
    # without it the sure box is a group of one: a comparison is still refused, not guessed
    assert decide("the box on the left", [sure_box], p).index is None
    # a colour alone picks it (its shape only must not contradict): the red box
    assert decide("the red box", [sure_box, strip], p).index == 1
    # but a sure red cylinder beside it makes "the red cylinder" ambiguous, not a guess
    cyl = _desc(2, "red", "cylinder", -0.2, 0.5)
    assert decide("the red cylinder", [sure_box, strip, cyl], p).index is None


def test_an_object_seen_only_above_a_nearer_one_is_never_the_answer():
    orange_ball = _desc(0, "orange", "sphere", 0.2, 0.4)
    cereal_top = _desc(1, "orange", "box", -0.3, 0.6, truncated=True, base_hidden=True)
    p = MatchParams()
    d = decide("the orange one", [orange_ball, cereal_top], p)
    assert d.index is None and "fit alike" in d.reason
    assert decide("the orange one", [cereal_top], p).index is None
    assert decide("the orange ball", [orange_ball, cereal_top], p).index == 0


def test_sizes_compare_only_when_known():
    big = _desc(0, "green", "box", 0.0, 0.5, volume_m3=2e-3, height_m=0.12)
    small_cut = _desc(1, "yellow", "box", 0.3, 0.5, volume_m3=4e-4, height_m=0.05,
                      truncated=True, border=True, occluded_fraction=0.5, top_fraction=0.0)
    p = MatchParams()
    # the cut-off box may be bigger than it looks: no "biggest", no "tallest"
    assert decide("the biggest box", [big, small_cut], p).index is None
    assert decide("the tallest box", [big, small_cut], p).index is None
    # with its top in view its height is measured; a corner cut off hides little of it
    seen_top = _desc(1, "yellow", "box", 0.3, 0.5, volume_m3=4e-4, height_m=0.05,
                     truncated=True, border=True, occluded_fraction=0.5, top_fraction=0.2)
    assert decide("the tallest box", [big, seen_top], p).index == 0
    corner = _desc(1, "yellow", "box", 0.3, 0.5, volume_m3=4e-4, height_m=0.05,
                   truncated=True, border=True, occluded_fraction=0.1)
    assert decide("the biggest box", [big, corner], p).index == 0


@pytest.fixture(scope="module")
def dev2_frames():
    """Scenes of the second development set (never the evaluation set) rendered once."""
    from safe_teleop_eval.grounding import ground_cases

    data = ground_cases.load_set("dev2")
    names = ("clutter_8011", "clutter_8005", "clutter_8018", "clutter_8036")
    return {e["name"]: ground_cases.render_entry(e) for e in data["scenes"]
            if e["name"] in names}


def _grounded_to(frame, det):
    seg = frame["segmentation"]
    ids, counts = np.unique(seg[det.mask], return_counts=True)
    inv = {body: name for name, body in frame["ids"].items()}
    body = int(ids[np.argmax(counts)])
    truth = seg == body
    return inv.get(body), (truth & det.mask).sum() / float((truth | det.mask).sum())


@pytest.mark.parametrize("scene,phrase,expected", [
    # a red ball touching the red ketchup: split at the concave crease where they meet
    ("clutter_8011", "the red ball", "ball"),
    ("clutter_8011", "the red cylinder", "ketchup"),
    ("clutter_8011", "the red one", None),
    # a gray thermos in front of a white mug of the same (no) chroma: the lightness step at
    # the thermos' rim cuts
    ("clutter_8005", "the gray cylinder", "thermos"),
    ("clutter_8005", "the white one", "mug"),
    # a toolbox's side face at a grazing angle (a 3 px strip) joins the toolbox
    ("clutter_8018", "the yellow box", "toolbox"),
    ("clutter_8018", "the cylinder on the left", None),
    # only the top of the cereal box shows above the thermos: the orange ball is not the only
    # orange thing
    ("clutter_8036", "the orange one", None),
])
def test_dev_scenes_touching_occluded_and_grazing(backend, dev2_frames, scene, phrase,
                                                  expected):
    frame = dev2_frames[scene]
    result = ground(frame["rgb"], frame["cloud"], [phrase], backend)
    if expected is None:
        assert result.not_found == [phrase], [d.label for d in result.detections]
    else:
        assert len(result.detections) == 1, result.notes
        name, iou = _grounded_to(frame, result.detections[0])
        assert name == expected and iou > 0.8, (name, iou)


def test_flat_sides_rule_out_round_shapes():
    """A side whose normals do not turn over its span cannot belong to a cylinder or sphere of
    any radius the fits name: a flat strip of a box cut by the image border is no rival of a
    sure cylinder (pilot scene pick_place_009: a 1.6 cm strip of the sugar box beside the
    thermos), while a strip too short to show a bend, or one that bends, stays possible."""
    from safe_teleop.grounding.pixels.describe import SHAPES, _possible_shapes

    assert _possible_shapes(False, 75, 0.0156, 0.0, 0.0) == ("box",)
    assert _possible_shapes(True, 75, 0.0156, 0.0, 0.0) == SHAPES        # shape seen
    assert _possible_shapes(False, 14, 0.0051, 1e-4, 0.0) == ("box",)    # the same, 5 mm
    assert _possible_shapes(False, 75, 0.001, 0.0, 0.0) == SHAPES        # too short
    assert _possible_shapes(False, 5, 0.0156, 0.0, 0.0) == SHAPES        # too few sides
    # a 4 cm cylinder seen over 1.6 cm: its normals turn by ~0.4 rad
    assert "cylinder" in _possible_shapes(False, 75, 0.0156, 0.0156 / 0.04, 0.0)
    # a bend of a 25 cm radius: no cylinder the fits name (< 0.2 m x 1.5) is ruled out
    assert set(_possible_shapes(False, 75, 0.05, 0.05 / 0.25, 0.0)) == set(SHAPES)
    thermos = _desc(0, "gray", "cylinder", 0.2, 0.47, height_m=0.26)
    strip = _desc(1, "gray", "box", 0.37, 0.46, truncated=True, border=True, shape_sure=False,
                  occluded_fraction=0.68, width_m=0.0, length_m=0.03, volume_m3=0.0)
    known = [{"name": "thermos", "description": "gray thermos", "shape": "cylinder"}]
    p = MatchParams()
    # shape unseen and not ruled out: a possible thermos, the phrase is ambiguous
    d = decide("thermos", [thermos, strip], p, known)
    assert d.index is None and "fit alike" in d.reason and d.candidates == [0, 1]
    strip.possible_shapes = ("box",)
    d = decide("thermos", [thermos, strip], p, known)
    assert d.index == 0 and d.candidates == []
    assert decide("the gray cylinder", [thermos, strip], p).index == 0
    # it may still be a box: "the gray box" is not the thermos
    assert decide("the gray box", [thermos, strip], p).index == 1


def test_ambiguous_candidates_are_every_segment_that_may_be_meant():
    p = MatchParams()
    a = _desc(0, "red", "box", 0.20, 0.5)
    b = _desc(1, "red", "box", 0.17, 0.5)
    c = _desc(2, "red", "box", -0.3, 0.5)
    g = _desc(3, "green", "box", 0.5, 0.5)
    d = decide("the red box", [a, b, c, g], p)
    assert d.index is None and d.candidates == [0, 1, 2]       # never the green one
    d = decide("the red box on the left", [a, b, c, g], p)
    assert d.index is None and "too close" in d.reason and sorted(d.candidates) == [0, 1]
    assert decide("the red box on the left", [a, c], p).candidates == []   # answered
    d = decide("the green box on the left", [a, g], p)       # a comparison of one member
    assert d.index is None and d.candidates == [3]
    assert decide("the purple elephant", [a, g], p).candidates == []   # nothing to check
    # sizes not known: a cut-off box may be bigger than it looks, so for "smallest" the next
    # one may be meant too; for "biggest" it may be the biggest
    cut = _desc(4, "yellow", "box", 0.3, 0.5, volume_m3=1e-4, height_m=0.05, truncated=True,
                border=True, occluded_fraction=0.5, top_fraction=0.0)
    mid = _desc(5, "green", "box", 0.0, 0.5, volume_m3=6e-4)
    big = _desc(6, "red", "box", -0.3, 0.5, volume_m3=3e-3)
    assert decide("the smallest box", [cut, mid, big], p).candidates == [4, 5]
    assert decide("the biggest box", [cut, mid, big], p).candidates == [6, 4]
    assert decide("the blue box", [a, g], p).candidates == []          # nothing fits


def test_an_enable_grounds_every_candidate_an_identification_none(frame, backend):
    """The box and the bottle are too close in volume to tell 'the biggest object': an
    identification (what a DISABLE needs) refuses; an ENABLE grounds both, each its own
    obstacle (``key``), and says so. A phrase nothing fits is refused by both."""
    from safe_teleop.errors import BadInput
    from safe_teleop.grounding.types import keys_of

    phrases = ["the biggest object", "yellow box", "the green mug"]
    ident = ground(frame.rgb, frame.cloud, phrases, backend)
    assert [d.phrase for d in ident.detections] == ["yellow box"]
    assert ident.not_found == ["the biggest object", "the green mug"]
    enable = ground(frame.rgb, frame.cloud, phrases, backend, intent="enable")
    assert enable.not_found == ["the green mug"]               # nothing fits: still refused
    things = [d for d in enable.detections if d.phrase == "the biggest object"]
    assert [d.candidate for d in things] == [1, 2]
    assert [d.key for d in things] == ["the biggest object", "the biggest object#2"]
    assert things[0].label.startswith("pixels:yellow box") and "candidate 1/2" in things[0].label
    assert things[1].label.startswith("pixels:red cylinder")
    assert not (things[0].mask & things[1].mask).any()
    assert any("biggest" in n and "every one of its 2 candidates" in n for n in enable.notes)
    yellow = [d for d in enable.detections if d.phrase == "yellow box"]
    assert len(yellow) == 1 and yellow[0].candidate == 0 and yellow[0].key == "yellow box"
    assert (yellow[0].mask == ident.detections[0].mask).all()
    keys = ["the thing", "the thing#2", "the thing#x", "the things", "yellow box"]
    assert keys_of("the thing", keys) == ["the thing", "the thing#2"]
    with pytest.raises(BadInput):
        ground(frame.rgb, frame.cloud, phrases, backend, intent="remove")


def test_pilot_scene_009_grounds_the_thermos():
    """pick_place_009 (in dev3, never in the eval set): "évite le thermos gris" through the obstacle
    pipeline the pilot runs (parser, pixels, mesher): the thermos is grounded and meshed, from
    the thermos' own pixels (the twin's true segmentation)."""
    from safe_teleop import resources
    from safe_teleop.sim.evaluation.pipeline import ObstaclePipeline
    from safe_teleop.sim.scenes.scene import load_scene
    from safe_teleop.sim.twin.robot import Twin

    scene = load_scene(resources.scenes_dir() / "pick_place_009.yaml")
    twin = Twin(scene)
    try:
        pipe = ObstaclePipeline(scene, twin)
        report, add, remove = pipe.hear(scene.speech[0])
        assert report["grounding"] == "pixels" and report["not_found"] == [], report
        assert list(add) == ["thermos"] and remove == []
        frame = pipe.camera.render()
        view = pipe.grounder.last_view
        thermos = next(b for b, o in twin.objects.items() if o.name == "thermos")
        masks = [s.mask() for s in view.segments]
        best = max(masks, key=lambda m: int((frame.segmentation[m] == thermos).sum()))
        truth = frame.segmentation == thermos
        assert (truth & best).sum() / float((truth | best).sum()) > 0.8
    finally:
        close = getattr(twin, "close", None)
        if close:
            close()


def test_disabling_a_name_removes_its_candidates_in_the_mesher():
    """mesher_node's command handler (the real method on a real registry; publishers recorded):
    disabling 'thermos' removes 'thermos' and 'thermos#2' (both grounded for an ambiguous
    enable), not 'thermos_lid' nor 'mug'."""
    import threading
    import types

    from safe_teleop.meshing import MeshResult
    from safe_teleop.meshing.fallback import oriented_box
    from safe_teleop.meshing.registry import Registry
    from safe_teleop.nodes import mesher_node as node

    V, T = oriented_box(np.random.default_rng(0).uniform(-0.1, 0.1, (200, 3)), 0.0, 0.0)
    reg = Registry()
    for key in ("thermos", "thermos#2", "thermos_lid", "mug"):
        reg.put(key, MeshResult(V, T, {}))
    sent = []
    pub = types.SimpleNamespace(publish=sent.append)
    fake = types.SimpleNamespace(
        registry=reg, views_lock=threading.Lock(), views={}, pub_objects=pub, pub_markers=pub,
        _MarkerArray=lambda markers: ("markers", len(markers)), world_frame="world",
        rospy=types.SimpleNamespace(Time=types.SimpleNamespace(now=lambda: None),
                                    loginfo=lambda *a: None),
        _save=lambda: None, _status=lambda s: None)
    node.MesherNode._handle_command(fake, types.SimpleNamespace(disable=["thermos"]))
    assert reg.ids() == ["mug", "thermos_lid"]
    removed = [m.id for m in sent if hasattr(m, "id")]
    assert removed == ["thermos", "thermos#2"]


@pytest.mark.parametrize("scene", ["clutter_8011", "clutter_8036"])
def test_coarse_graph_on_views_equals_the_gathered_one(dev2_frames, scene):
    """The coarse graph built on strided views (``_grid_components``, taken for frames whose
    grid is mostly nodes) gives the very labels and normals of the gathered one
    (``_components`` / ``_node_normals``): the choice between them is speed only."""
    from safe_teleop.grounding.pixels import segments as S
    from safe_teleop.grounding.pixels.colors import lab_chroma_of_keys, lut_keys
    from safe_teleop.grounding.projection import valid_mask

    f = dev2_frames[scene]
    cloud = f["cloud"].astype(np.float32)
    valid = valid_mask(cloud)
    plane = fit_plane(cloud, valid)
    params = SegmentParams()
    s = params.graph_stride
    n32 = plane.normal.astype(np.float32)
    heights = np.where(valid, cloud @ n32 + np.float32(plane.d), -np.inf)
    H, W = valid.shape
    Hs, Ws = (H + s - 1) // s, (W + s - 1) // s
    g_above = (heights > params.min_height_m)[::s, ::s]
    g_idx = np.flatnonzero(g_above.ravel())
    g_node = np.full(Hs * Ws, -1, dtype=np.int64)
    g_node[g_idx] = np.arange(len(g_idx))
    g_pix = (g_idx // Ws) * (s * W) + (g_idx % Ws) * s
    keys = lut_keys(f["rgb"])
    lab, ch = lab_chroma_of_keys(keys.ravel()[g_pix])
    flat = cloud.reshape(-1, 3)
    above = (heights > params.min_height_m).ravel()
    nrm = S._node_normals(flat, g_pix, above, H, W, params)
    gx, gy, gz = (np.ascontiguousarray(cloud[::s, ::s, j]) for j in range(3))
    views = np.stack(S._grid_normals(gx, gy, gz, g_above, params.normal_step_px // s, params),
                     axis=-1).reshape(-1, 3)[g_idx]
    assert np.isfinite(nrm).any(axis=1).sum() > 1000
    assert np.array_equal(views, nrm, equal_nan=True)
    gathered = S._components(g_idx, flat[g_pix, 2], ch, lab[:, 0], nrm, flat[g_pix], g_node,
                             Hs, Ws, params, 15)
    on_views = S._grid_components(keys, cloud, g_above, g_node.reshape(Hs, Ws), s, params, 15)
    assert len(np.unique(gathered[gathered >= 0])) >= 3
    assert np.array_equal(gathered, on_views)
