"""The transformers backend end to end on tiny random Grounding DINO + SAM (no download).

The models are random, so the tests check the plumbing the real models go through: loading
with the Auto classes from a local directory, one prompt for all phrases, post-processing with
the installed transformers' argument names, thresholds, SAM prompted with the boxes, and the
mask selecting the organized cloud's points.
"""

import inspect

import numpy as np
import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("transformers")

from safe_teleop.errors import BadInput  # noqa: E402
from safe_teleop.grounding import GroundingParams, ground, make_backend  # noqa: E402
from safe_teleop.grounding.projection import valid_mask  # noqa: E402
from safe_teleop.grounding.transformers_backend import (  # noqa: E402
    WeightsMissing,
    _box_mask,
    phrase_token_spans,
    threshold_kwargs,
)
from safe_teleop_eval.grounding.synthetic_scene import render_scene  # noqa: E402
from safe_teleop_eval.grounding.tiny_models import save_tiny_models  # noqa: E402

PHRASES = ["red cylinder", "yellow box", "blue ball"]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    return save_tiny_models(str(tmp_path_factory.mktemp("tiny_models")))


@pytest.fixture(scope="module")
def frame():
    return render_scene()


def params(tiny, **kw):
    base = dict(backend="transformers", detector_model=tiny["detector"], mask_model=tiny["sam"],
                device="cpu", box_threshold=0.0, text_threshold=0.0, min_points=1)
    base.update(kw)
    return GroundingParams(**base)


@pytest.fixture(scope="module")
def backend_open(tiny):
    """Thresholds at 0: every phrase gets its best box."""
    return make_backend(params(tiny))


def test_end_to_end_shapes_and_mask_to_cloud(backend_open, frame):
    assert backend_open.device == "cpu" and backend_open.segmenter is not None
    result = ground(frame.rgb, frame.cloud, PHRASES, backend_open, min_points=1)
    assert result.backend == "transformers"
    h, w = frame.rgb.shape[:2]
    found = [d.phrase for d in result.detections] + result.not_found
    assert sorted(found) == sorted(PHRASES)
    assert len(result.detections) >= 1
    valid = valid_mask(frame.cloud)
    for det in result.detections:
        x0, y0, x1, y1 = det.box
        assert 0.0 <= x0 <= x1 <= w and 0.0 <= y0 <= y1 <= h
        assert 0.0 < det.score <= 1.0
        assert det.mask.shape == (h, w) and det.mask.dtype == bool
        # clip_mask_to_box: the SAM mask stays inside its box
        assert not np.any(det.mask & ~_box_mask(det.box, h, w))
        # the points are exactly the valid cloud points under the mask, in pixel order
        sel = det.mask & valid
        assert det.points.shape == (int(sel.sum()), 3)
        np.testing.assert_array_equal(det.points, frame.cloud[sel])
    assert set(result.timings) == {"setup", "detect", "project"}


def test_one_prompt_per_command_and_phrase_spans(backend_open, frame):
    calls = []
    proc = backend_open.detector_processor
    original = type(proc).__call__

    def spy(self, *args, **kwargs):
        calls.append(kwargs.get("text"))
        return original(self, *args, **kwargs)

    type(proc).__call__ = spy
    try:
        ground(frame.rgb, frame.cloud, PHRASES, backend_open)
    finally:
        type(proc).__call__ = original
    assert calls == ["red cylinder. yellow box. blue ball."]
    ids = proc.tokenizer("red cylinder. yellow box. blue ball.").input_ids
    tok = proc.tokenizer
    spans = phrase_token_spans(ids, tok.convert_tokens_to_ids(["."]),
                               [tok.cls_token_id, tok.sep_token_id, tok.pad_token_id])
    assert spans == [[1, 2], [4, 5], [7, 8]]


def test_thresholds(tiny, backend_open, frame):
    """A text_threshold just above a phrase's score drops it, just below keeps the same box; a
    box_threshold above every query's score drops everything."""
    phrase = PHRASES[0]
    open_result = ground(frame.rgb, frame.cloud, [phrase], backend_open, min_points=1)
    det = open_result.by_phrase(phrase)
    assert det is not None
    below = make_backend(params(tiny, text_threshold=det.score - 1e-4, warm_up=False))
    kept = ground(frame.rgb, frame.cloud, [phrase], below, min_points=1).by_phrase(phrase)
    assert kept is not None and kept.score == pytest.approx(det.score)
    assert kept.box == pytest.approx(det.box)
    above = make_backend(params(tiny, text_threshold=min(1.0, det.score + 1e-4), warm_up=False))
    assert ground(frame.rgb, frame.cloud, [phrase], above).not_found == [phrase]
    # every detection of a multi-phrase command clears both thresholds
    mid = make_backend(params(tiny, box_threshold=0.3, text_threshold=0.3, warm_up=False))
    result = ground(frame.rgb, frame.cloud, PHRASES, mid, min_points=1)
    assert sorted([d.phrase for d in result.detections] + result.not_found) == sorted(PHRASES)
    assert all(d.score > 0.3 for d in result.detections)
    none = make_backend(params(tiny, box_threshold=1.0, warm_up=False))
    result = ground(frame.rgb, frame.cloud, PHRASES, none)
    assert result.detections == [] and sorted(result.not_found) == sorted(PHRASES)


def test_box_masks_without_sam(tiny, frame):
    backend = make_backend(params(tiny, mask_backend="box", mask_model="", warm_up=False))
    assert backend.segmenter is None
    result = ground(frame.rgb, frame.cloud, PHRASES[:1], backend, min_points=1)
    det = result.detections[0]
    np.testing.assert_array_equal(det.mask, _box_mask(det.box, *frame.rgb.shape[:2]))


def test_threshold_argument_names_follow_the_signature():
    def new_api(outputs, input_ids=None, threshold=0.25, text_threshold=0.25, target_sizes=None):
        pass

    def old_api(outputs, input_ids, box_threshold=0.25, text_threshold=0.25, target_sizes=None):
        pass

    assert threshold_kwargs(new_api, 0.3, 0.2) == {"threshold": 0.3, "text_threshold": 0.2}
    assert threshold_kwargs(old_api, 0.3, 0.2) == {"box_threshold": 0.3, "text_threshold": 0.2}
    from transformers import GroundingDinoProcessor
    installed = inspect.signature(GroundingDinoProcessor.post_process_grounded_object_detection)
    assert "text_threshold" in installed.parameters


def test_missing_weights_say_how_to_get_them(tiny, tmp_path, monkeypatch):
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    monkeypatch.setenv("HF_HOME", str(tmp_path / "hf"))
    p = GroundingParams(backend="transformers", detector_model="IDEA-Research/grounding-dino-tiny",
                        device="cpu")
    with pytest.raises(WeightsMissing, match="hf download IDEA-Research/grounding-dino-tiny"):
        make_backend(p)
    p = GroundingParams(backend="transformers", detector_model=str(tmp_path / "nowhere"),
                        device="cpu")
    with pytest.raises(WeightsMissing, match="does not exist"):
        make_backend(p)
    p = params(tiny, mask_model="./models/sam-vit-base", warm_up=False)
    with pytest.raises(WeightsMissing, match="hf download facebook/sam-vit-base"):
        make_backend(p)
    with pytest.raises(BadInput, match="is it a Grounding DINO checkpoint"):
        make_backend(params(tiny, detector_model=str(tmp_path), warm_up=False))  # empty dir


def test_bad_parameters():
    for kw in (dict(box_threshold=1.5), dict(text_threshold=float("nan")), dict(device="tpu"),
               dict(backend="yolo"), dict(mask_backend="sam3"), dict(min_points=-1)):
        with pytest.raises(BadInput):
            GroundingParams(**kw)
    with pytest.raises(BadInput, match="unknown"):
        GroundingParams.from_dict({"box_treshold": 0.3})


def test_wrong_checkpoint_kind_is_bad_input(tiny):
    """A SAM checkpoint configured as SAM 2 (or any mismatched files) is a clear BadInput."""
    with pytest.raises(BadInput, match="checkpoint") as info:
        make_backend(params(tiny, mask_backend="sam2", warm_up=False))
    assert not isinstance(info.value, WeightsMissing)
    with pytest.raises(BadInput):
        make_backend(params(tiny, detector_model=tiny["sam"], warm_up=False))


def test_hub_layout_with_preprocessor_config_loads_without_torchvision(tiny, frame, tmp_path):
    """The hub repos (IDEA-Research/grounding-dino-*, facebook/sam-vit-*) ship the image
    processor as preprocessor_config.json naming the torchvision-backed class; without
    torchvision the Auto classes must fall back to the PIL processors."""
    import json
    import shutil

    dirs = {}
    for key, cls in (("detector", "GroundingDinoProcessor"), ("sam", "SamProcessor")):
        d = tmp_path / key
        shutil.copytree(tiny[key], str(d))
        config = json.loads((d / "processor_config.json").read_text())
        image = config.pop("image_processor")
        image["processor_class"] = cls
        (d / "preprocessor_config.json").write_text(json.dumps(image))
        (d / "processor_config.json").unlink()
        dirs[key] = str(d)
    backend = make_backend(params({"detector": dirs["detector"], "sam": dirs["sam"]},
                                  warm_up=False))
    result = ground(frame.rgb, frame.cloud, PHRASES, backend, min_points=1)
    assert sorted([d.phrase for d in result.detections] + result.not_found) == sorted(PHRASES)
