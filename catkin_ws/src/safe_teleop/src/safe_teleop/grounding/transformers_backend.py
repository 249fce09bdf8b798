"""The ``transformers`` grounding backend: Grounding DINO boxes, then SAM (or SAM 2) masks.

* Detection: ``AutoModelForZeroShotObjectDetection`` + ``AutoProcessor`` (Grounding DINO), all
  phrases of one command in one prompt ``"red box. blue cylinder."``, boxes from the processor's
  ``post_process_grounded_object_detection`` (its threshold argument is ``threshold`` in current
  transformers and was ``box_threshold`` before 4.51: the name is read from the signature).
* Phrase of a box: the phrase whose tokens have the highest probability for that box (the prompt
  is split into one token span per phrase at the ``.`` tokens), kept only when that probability
  is above ``text_threshold``; best box per phrase.
* Masks: SAM (``SamModel`` / ``SamProcessor``) or SAM 2 (``Sam2Model`` / ``Sam2Processor``)
  prompted with the boxes, one batched call; or the boxes themselves (``mask_backend: box``).

torch and transformers are imported when the backend loads, not when this module is imported.
Weights come from a local directory or the local Hugging Face cache only
(``local_files_only``); when they are missing, ``WeightsMissing`` says how to get them.
"""

import inspect
import os
import time
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.grounding import phrases as phrase_utils
from safe_teleop.grounding.params import GroundingParams
from safe_teleop.grounding.types import Detection2D

NAME = "transformers"

HOW_TO_GET_WEIGHTS = (
    "download once on a machine with network access, e.g. `hf download {model}` (Hugging Face "
    "cache, then copy ~/.cache/huggingface/hub to this machine) or `hf download {model} "
    "--local-dir /models/{short}` and set the model parameter to that directory; see "
    "docs/grounding.md")


class WeightsMissing(BadInput):
    """The configured model is neither a local directory nor in the Hugging Face cache."""


LOAD_ERRORS = (OSError, ValueError, KeyError, AttributeError, TypeError)


def _load_error(kind: str, model: str, exc: Exception) -> BadInput:
    """WeightsMissing (with how to get them) when the files are absent, else a BadInput saying
    the checkpoint is not what ``kind`` needs (e.g. a SAM checkpoint given as SAM 2)."""
    if not isinstance(exc, OSError) and type(exc).__name__ != "HFValidationError":
        return BadInput("%s model %r could not be built from its files (%s: %s): is it a %s "
                        "checkpoint?" % (kind, model, type(exc).__name__,
                                         str(exc).splitlines()[0][:200] if str(exc) else "",
                                         kind))
    short = model.rstrip("/").split("/")[-1] or model
    return WeightsMissing("%s model %r could not be loaded (%s: %s). To get it: %s"
                          % (kind, model, type(exc).__name__, str(exc).splitlines()[0][:200]
                             if str(exc) else "", HOW_TO_GET_WEIGHTS.format(model=model,
                                                                           short=short)))


def _import_torch():
    try:
        import torch  # noqa: F401
        import transformers  # noqa: F401
    except ImportError as exc:
        raise BadInput("the transformers backend needs torch and transformers: "
                       "pip install -r requirements/grounding.txt (%s)" % exc) from exc
    return torch


def threshold_kwargs(post_process: Any, box_threshold: float, text_threshold: float
                     ) -> Dict[str, float]:
    """The keyword arguments for ``post_process_grounded_object_detection`` in the installed
    transformers: ``threshold`` (>= 4.51) or ``box_threshold`` (older), and ``text_threshold``."""
    names = inspect.signature(post_process).parameters
    out = {"text_threshold": float(text_threshold)}
    if "threshold" in names:
        out["threshold"] = float(box_threshold)
    elif "box_threshold" in names:
        out["box_threshold"] = float(box_threshold)
    else:
        raise RuntimeError("post_process_grounded_object_detection takes neither threshold nor "
                           "box_threshold: unsupported transformers version")
    return out


def phrase_token_spans(input_ids: Sequence[int], separator_ids: Sequence[int],
                       special_ids: Sequence[int]) -> List[List[int]]:
    """Token positions of each ``.``-terminated phrase of a Grounding DINO prompt.

    input_ids: the prompt's token ids ([CLS] w w . w . [SEP]); separator_ids: the ids of ``.``;
    special_ids: [CLS], [SEP], [PAD] ids (skipped). Returns one list of positions per phrase.
    """
    spans = []  # type: List[List[int]]
    current = []  # type: List[int]
    seps, specials = set(int(s) for s in separator_ids), set(int(s) for s in special_ids)
    for pos, tok in enumerate(int(t) for t in input_ids):
        if tok in specials:
            continue
        if tok in seps:
            if current:
                spans.append(current)
            current = []
        else:
            current.append(pos)
    if current:
        spans.append(current)
    return spans


class TransformersBackend:
    """Grounding DINO + SAM through transformers (see module docstring)."""

    name = NAME

    def __init__(self, params: GroundingParams):
        self.params = params
        self.torch = None  # type: Any
        self.device = "cpu"
        self.detector = None  # type: Any
        self.detector_processor = None  # type: Any
        self.segmenter = None  # type: Any
        self.segmenter_processor = None  # type: Any
        self.load_seconds = 0.0

    # -- loading ---------------------------------------------------------------------------
    def _resolve(self, model: str, example_id: str) -> Tuple[str, Dict[str, Any]]:
        """A local directory as is; a hub id ("owner/name") with local_files_only; anything
        else that looks like a path and does not exist raises WeightsMissing."""
        text = str(model).strip()
        path = os.path.expanduser(text)
        if os.path.isdir(path):
            return path, {}
        if text.startswith((".", "/", "~")) or text.count("/") != 1:
            raise WeightsMissing("model directory %r does not exist. To get it: %s"
                                 % (model, HOW_TO_GET_WEIGHTS.format(
                                     model=example_id, short=example_id.split("/")[-1])))
        return text, {"local_files_only": bool(self.params.local_files_only)}

    def load(self) -> None:
        """Load the models (CPU, or CUDA when present and allowed); warm up if configured."""
        if self.detector is not None:
            return
        t0 = time.perf_counter()
        torch = _import_torch()
        self.torch = torch
        from transformers import AutoModelForZeroShotObjectDetection, AutoProcessor

        want = self.params.device
        if want == "cuda" and not torch.cuda.is_available():
            raise BadInput("device is cuda but torch sees no GPU (torch %s)" % torch.__version__)
        self.device = "cuda" if want in ("auto", "cuda") and torch.cuda.is_available() else "cpu"
        dtype = getattr(torch, self.params.dtype) if self.device == "cuda" else torch.float32

        source, kwargs = self._resolve(self.params.detector_model,
                                        "IDEA-Research/grounding-dino-tiny")
        try:
            self.detector_processor = AutoProcessor.from_pretrained(source, **kwargs)
            self.detector = AutoModelForZeroShotObjectDetection.from_pretrained(source, **kwargs)
        except LOAD_ERRORS as exc:
            raise _load_error("Grounding DINO", self.params.detector_model, exc) from exc
        self.detector.to(self.device, dtype=dtype).eval()

        if self.params.mask_backend != "box":
            source, kwargs = self._resolve(self.params.mask_model, "facebook/sam-vit-base")
            try:
                if self.params.mask_backend == "sam2":
                    from transformers import Sam2Model, Sam2Processor
                    self.segmenter_processor = Sam2Processor.from_pretrained(source, **kwargs)
                    self.segmenter = Sam2Model.from_pretrained(source, **kwargs)
                else:
                    from transformers import SamModel, SamProcessor
                    self.segmenter_processor = SamProcessor.from_pretrained(source, **kwargs)
                    self.segmenter = SamModel.from_pretrained(source, **kwargs)
            except ImportError as exc:
                raise BadInput("mask backend %s is not available in this transformers (SAM 2 "
                               "also needs torchvision): %s"
                               % (self.params.mask_backend, exc)) from exc
            except LOAD_ERRORS as exc:
                raise _load_error("SAM" if self.params.mask_backend == "sam" else "SAM 2",
                                  self.params.mask_model, exc) from exc
            self.segmenter.to(self.device, dtype=dtype).eval()
        self.load_seconds = time.perf_counter() - t0
        if self.params.warm_up:
            self.warm_up()

    def warm_up(self) -> None:
        """One inference on a gray 480x640 image, so the first real command is not slowed by
        lazy initialisation (CUDA kernels, allocator)."""
        self.load()
        rgb = np.full((480, 640, 3), 127, dtype=np.uint8)
        self._detect_boxes(rgb, ["object"], threshold_override=0.0)
        if self.segmenter is not None:
            self._masks(rgb, [(100.0, 100.0, 300.0, 300.0)])

    # -- inference -------------------------------------------------------------------------
    def _detect_boxes(self, rgb: np.ndarray, phrases: Sequence[str],
                      threshold_override: Optional[float] = None
                      ) -> List[Tuple[str, float, Tuple[float, float, float, float], str]]:
        """(phrase, score, box px, label) of the best box per phrase, phrases in order."""
        torch = self.torch
        proc = self.detector_processor
        prompt = phrase_utils.grounding_dino_prompt(phrases)
        inputs = proc(images=rgb, text=prompt, return_tensors="pt")
        inputs = _to_device(inputs, self.device, self.detector.dtype)
        with torch.no_grad():
            outputs = self.detector(**inputs)
        # post_process and the phrase assignment below must see the same float32 scores
        # (fp16 / bf16 models on CUDA would otherwise round differently at the threshold).
        outputs.logits = outputs.logits.float()
        outputs.pred_boxes = outputs.pred_boxes.float()
        box_thr = self.params.box_threshold if threshold_override is None else threshold_override
        text_thr = self.params.text_threshold if threshold_override is None else threshold_override
        post = proc.post_process_grounded_object_detection
        height, width = rgb.shape[:2]
        results = post(outputs, inputs["input_ids"], target_sizes=[(height, width)],
                       **threshold_kwargs(post, box_thr, text_thr))[0]
        # The same queries post_process kept (score = max token probability > threshold).
        probs = torch.sigmoid(outputs.logits[0])  # (queries, tokens)
        keep = probs.max(dim=-1).values > box_thr
        kept_probs = probs[keep].cpu().numpy()
        boxes = results["boxes"].float().cpu().numpy()
        # "text_labels" since transformers 4.51; "labels" (the same strings) before.
        labels = list(results["text_labels"] if "text_labels" in results
                      else results.get("labels", []))
        if kept_probs.shape[0] != boxes.shape[0]:
            raise RuntimeError("post_process kept %d boxes but %d queries pass the threshold: "
                               "unsupported transformers version" % (boxes.shape[0],
                                                                     kept_probs.shape[0]))
        tok = proc.tokenizer
        separators = tok.convert_tokens_to_ids(["."])
        specials = [i for i in (tok.cls_token_id, tok.sep_token_id, tok.pad_token_id)
                    if i is not None]
        ids = inputs["input_ids"][0].cpu().tolist()
        spans = phrase_token_spans(ids, separators, specials)
        if len(spans) > len(phrases):
            raise RuntimeError("the prompt %r split into %d phrases, expected %d"
                               % (prompt, len(spans), len(phrases)))
        # spans may be fewer when the prompt was truncated (max_text_len): those phrases are lost.
        out = []
        if kept_probs.shape[0] == 0 or not spans:
            return out
        n_tok = kept_probs.shape[1]
        span_scores = np.stack([kept_probs[:, [p for p in span if p < n_tok]].max(axis=1)
                                if any(p < n_tok for p in span) else np.zeros(len(kept_probs))
                                for span in spans], axis=1)  # (kept, phrases)
        owner = span_scores.argmax(axis=1)
        for k in range(len(spans)):
            candidates = np.flatnonzero((owner == k) & (span_scores[:, k] > text_thr))
            if candidates.size == 0:
                continue
            best = candidates[np.argmax(span_scores[candidates, k])]
            x0, y0, x1, y1 = [float(v) for v in boxes[best]]
            box = (max(0.0, x0), max(0.0, y0), min(float(width), x1), min(float(height), y1))
            label = labels[best] if best < len(labels) else ""
            out.append((phrases[k], float(span_scores[best, k]), box, str(label)))
        return out

    def _masks(self, rgb: np.ndarray, boxes: Sequence[Tuple[float, float, float, float]]
               ) -> List[np.ndarray]:
        """(H, W) bool mask per box: SAM / SAM 2 prompted with the boxes, or the boxes."""
        height, width = rgb.shape[:2]
        if self.segmenter is None:
            return [_box_mask(b, height, width) for b in boxes]
        torch = self.torch
        proc = self.segmenter_processor
        inputs = proc(images=rgb, input_boxes=[[list(map(float, b)) for b in boxes]],
                      return_tensors="pt")
        model_inputs = _to_device({k: v for k, v in inputs.items()
                                   if k in ("pixel_values", "input_boxes")},
                                  self.device, self.segmenter.dtype)
        with torch.no_grad():
            outputs = self.segmenter(**model_inputs, multimask_output=False)
        pred = outputs.pred_masks.float().cpu()
        if self.params.mask_backend == "sam2":
            masks = proc.post_process_masks(pred, inputs["original_sizes"])[0]
        else:
            masks = proc.post_process_masks(pred, inputs["original_sizes"],
                                            inputs["reshaped_input_sizes"])[0]
        masks = np.asarray(masks.numpy() if hasattr(masks, "numpy") else masks).astype(bool)
        masks = masks.reshape(len(boxes), -1, height, width)[:, 0]
        return [masks[i] for i in range(len(boxes))]

    def detect(self, rgb: np.ndarray, phrases: Sequence[str], **_: Any) -> List[Detection2D]:
        """Best detection per phrase with its mask; phrases without one are left out."""
        self.load()
        found = self._detect_boxes(rgb, phrases)
        if not found:
            return []
        masks = self._masks(rgb, [f[2] for f in found])
        height, width = rgb.shape[:2]
        out = []
        for (phrase, score, box, label), mask in zip(found, masks):
            if self.params.clip_mask_to_box:
                mask = mask & _box_mask(box, height, width)
            out.append(Detection2D(phrase=phrase, score=score, box=box, mask=mask, label=label))
        return out


def _to_device(inputs: Any, device: str, dtype: Any) -> Dict[str, Any]:
    """Move processor outputs to ``device``; floating tensors take the model's dtype (fp16 /
    bf16 on CUDA), integer ones (token ids, masks) keep theirs."""
    out = {}
    for key, value in dict(inputs).items():
        if hasattr(value, "to"):
            value = value.to(device)
            if value.is_floating_point():
                value = value.to(dtype)
        out[key] = value
    return out


def _box_mask(box: Sequence[float], height: int, width: int) -> np.ndarray:
    """(H, W) bool, True on the pixels whose centre lies in box (x0, y0, x1, y1) px."""
    x0, y0, x1, y1 = box
    mask = np.zeros((height, width), dtype=bool)
    c0, r0 = int(max(0, np.ceil(x0 - 0.5))), int(max(0, np.ceil(y0 - 0.5)))
    c1, r1 = int(min(width, np.ceil(x1 - 0.5))), int(min(height, np.ceil(y1 - 0.5)))
    if c1 > c0 and r1 > r0:
        mask[r0:r1, c0:c1] = True
    return mask
