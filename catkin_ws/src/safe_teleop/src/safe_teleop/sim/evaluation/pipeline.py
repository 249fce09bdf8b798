"""The obstacle pipeline inside a replay: speech text -> parser -> grounding -> mesher.

The same stages the live graph runs (command_node, segmentation_node, mesher_node), called in
process on the twin's head camera so that a replay stays deterministic:

1. ``safe_teleop.parsing.parse`` turns the transcript into enable/disable lists of canonical
   object names (the scene's objects are the known objects: name + description);
2. the twin renders the head camera (RGB, organized cloud, segmentation) and
   ``safe_teleop.grounding.ground`` picks each enabled object's points (camera frame) with the
   ``pixels`` backend (default: support plane, segments, descriptions matched to the object's
   description from the scene, no weights), or, for diagnosis, the ``oracle`` (the simulator's
   segmentation; every report says which one ran, ``grounding``). A name the backend cannot
   ground is reported in ``not_found`` with the reason (``not_grounded``), never meshed; a
   name that several segments may be (ambiguous) grounds every one of them (an enable: the
   obstacles only grow), each its own obstacle ``name``, ``name#2``, ... (``Detection.key``);
3. ``safe_teleop.meshing.mesh_object`` makes a conservative convex hull in the world frame,
   which goes to the controller as an obstacle (``set_obstacle``); disabled names are removed.

Speech given as a wav file is transcribed first, in process, with the offline ASR
(``safe_teleop.speech``, pocketsphinx by default) and the scene's object names and descriptions
as its vocabulary (separate phrases).
"""

import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.sim.scenes.scene import Scene, SpeechEntry
from safe_teleop.sim.twin.camera import Camera, CameraParams
from safe_teleop.sim.twin.robot import Twin

Mesh = Tuple[np.ndarray, np.ndarray]  # vertices (N x 3, m, world), triangles (M x 3)


def mesher_config(path: Optional[Path] = None) -> Tuple[str, Any]:
    """(pipeline, MesherParams) of the mesher node: ``pipeline`` and the ``mesher:`` section of
    ``path`` (default config/mesher.yaml). BadInput for an unreadable file or unknown pipeline."""
    import yaml

    from safe_teleop import resources
    from safe_teleop.meshing.params import PIPELINES, load_yaml

    path = Path(path) if path is not None else resources.config_dir() / "mesher.yaml"
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise BadInput("cannot read %s: %s" % (path, exc)) from exc
    pipeline = str(data.get("pipeline", "complete"))
    if pipeline not in PIPELINES:  # the mesher node's own check
        raise BadInput("%s: pipeline must be one of %s, got %r"
                       % (path, ", ".join(PIPELINES), pipeline))
    return pipeline, load_yaml(str(path))


class ObstaclePipeline:
    """Parser + grounding + mesher on a twin; keeps the current obstacle set.

    grounding: "pixels" (default) or "oracle" (diagnosis only).
    """

    def __init__(self, scene: Scene, twin: Twin, camera_params: Optional[CameraParams] = None,
                 parser_backend: str = "lexicon", mesh_pipeline: Optional[str] = None,
                 asr_backend: str = "pocketsphinx", grounding: str = "pixels") -> None:
        if grounding not in ("pixels", "oracle"):
            raise BadInput("pipeline grounding must be pixels or oracle, got %r" % (grounding,))
        self.scene = scene
        self.twin = twin
        self.camera = Camera(twin, camera_params or CameraParams())
        self.parser_backend = parser_backend
        # the mesher node's pipeline and parameters (config/mesher.yaml), so the twin's
        # obstacles are the ones the robot's mesher makes; mesh_pipeline overrides the pipeline
        self.mesh_pipeline, self.mesh_params = mesher_config()
        if mesh_pipeline is not None:
            self.mesh_pipeline = mesh_pipeline
        self.known = [{"name": o.name, "description": o.description} for o in scene.objects]
        self.oracle_objects = [{"id": body, "name": obj.name, "description": obj.description}
                               for body, obj in twin.objects.items()]
        # the known objects the pixels backend reads a name through: description + shape
        self.known_objects = [{"name": o.name, "description": o.description,
                               **({"shape": o.shape} if o.shape in ("box", "cylinder", "sphere")
                                  else {})} for o in scene.objects]
        self.grounding = grounding
        self.grounder: Optional[Any] = None
        self.asr_backend = asr_backend
        self.recognizer: Optional[Any] = None
        self.vocabulary = []
        for o in scene.objects:
            for phrase in (o.name, o.description):
                if phrase and phrase not in self.vocabulary:
                    self.vocabulary.append(phrase)
        self.active: List[str] = []
        self.meshes: Dict[str, Mesh] = {}

    def transcribe(self, wav_path: str) -> str:
        """The ASR's transcript of a wav file (BadInput if it cannot be read or recognised)."""
        from safe_teleop.speech import audio, make_recognizer

        if self.recognizer is None:
            self.recognizer = make_recognizer(self.asr_backend, {})
        clip = audio.load_wav(wav_path)
        return self.recognizer.transcribe(clip.samples, clip.rate_hz,
                                          vocabulary=self.vocabulary).text

    def hear(self, entry: SpeechEntry) -> Tuple[Dict[str, Any], Dict[str, Mesh], List[str]]:
        """Process one utterance: (report, meshes to add, obstacle ids to remove)."""
        from safe_teleop.grounding import ground
        from safe_teleop.grounding.types import keys_of
        from safe_teleop.meshing.api import mesh_object
        from safe_teleop.parsing.parser import parse

        report: Dict[str, Any] = {"t": entry.t, "text": entry.text}
        t0 = time.perf_counter()
        text = entry.text
        if text is None:
            try:
                text = self.transcribe(str(entry.wav))
            except BadInput as exc:
                report.update({"wav": entry.wav, "skipped": "ASR failed: %s" % exc})
                return report, {}, []
            report.update({"wav": entry.wav, "transcript": text, "asr": self.asr_backend})
            if not text:
                report["skipped"] = "nothing recognised"
                return report, {}, []
        parsed = parse(text, self.known, active=list(self.active), backend=self.parser_backend)
        report.update({"enable": list(parsed.enable), "disable": list(parsed.disable),
                       "parser": parsed.backend})
        add: Dict[str, Mesh] = {}
        # a name's obstacles: its own and those of further candidates (``name#k``, below)
        remove = [k for n in parsed.disable for k in keys_of(n, list(self.meshes))]
        for name in remove:
            self.meshes.pop(name, None)
        for name in parsed.disable:
            if name in self.active:
                self.active.remove(name)
        wanted = [n for n in parsed.enable if n not in self.meshes]
        if wanted:
            frame = self.camera.render()
            if self.grounding == "oracle":
                grounded = ground(frame.rgb, frame.cloud, wanted, backend="oracle",
                                  segmentation=frame.segmentation, objects=self.oracle_objects)
            else:
                if self.grounder is None:
                    from safe_teleop.grounding import GroundingParams, make_backend

                    self.grounder = make_backend(GroundingParams(backend="pixels"))
                # an enable: a name several segments may be grounds every one of them, each
                # its own obstacle (det.key: name, name#2, ...), so none is left out
                grounded = ground(frame.rgb, frame.cloud, wanted, self.grounder,
                                  objects=self.known_objects, intent="enable")
            report["grounding"] = grounded.backend
            report["not_found"] = list(grounded.not_found)
            if grounded.not_found:
                report["not_grounded"] = [n for n in grounded.notes if "not grounded" in n]
            report["meshes"] = []
            for det in grounded.detections:
                try:
                    mesh = mesh_object(det.points, frame.T_world_camera, self.mesh_params,
                                       pipeline=self.mesh_pipeline)
                except BadInput as exc:
                    report.setdefault("mesh_errors", []).append("%s: %s" % (det.phrase, exc))
                    continue
                add[det.key] = (np.asarray(mesh.vertices_world, float),
                                np.asarray(mesh.triangles, np.int64))
                self.meshes[det.key] = add[det.key]
                if det.phrase not in self.active:
                    self.active.append(det.phrase)
                report["meshes"].append({"object": det.key, "points": int(len(det.points)),
                                         "vertices": int(len(mesh.vertices_world)),
                                         "fallback": mesh.fallback,
                                         "volume_m3": round(float(mesh.volume_m3), 6)})
        report["seconds"] = round(time.perf_counter() - t0, 4)
        return report, add, remove

    def bystanders(self, furniture: Tuple[str, ...] = ()) -> Tuple[Dict[str, Any], Dict[str, Mesh]]:
        """Every object the grounding backend segments in the head camera now, named or not,
        meshed by the same mesher: (report, meshes by id ``bystander_<k>``).

        pixels (default): every segment of the backend's view (support plane, segments; panels
        and segments beyond the plane's far edge left out, as for grounding); oracle
        (diagnosis): every scene object but ``furniture``, from the simulator's segmentation.
        A segment the mesher rejects is reported in ``mesh_errors`` and left out."""
        from safe_teleop.meshing.api import mesh_object

        t0 = time.perf_counter()
        frame = self.camera.render()
        report: Dict[str, Any] = {"grounding": self.grounding}
        clouds: List[Tuple[str, np.ndarray]] = []
        if self.grounding == "oracle":
            from safe_teleop.grounding import ground

            names = [o["name"] for o in self.oracle_objects if o["name"] not in furniture]
            grounded = ground(frame.rgb, frame.cloud, names, backend="oracle",
                              segmentation=frame.segmentation, objects=self.oracle_objects)
            clouds = [(det.key, det.points) for det in grounded.detections]
        else:
            if self.grounder is None:
                from safe_teleop.grounding import GroundingParams, make_backend

                self.grounder = make_backend(GroundingParams(backend="pixels"))
            view = self.grounder.view(frame.rgb, frame.cloud)
            report["notes"] = list(view.notes)
            clouds = [("segment %d" % seg.index, seg.points) for seg in view.segments]
        meshes: Dict[str, Mesh] = {}
        report["meshes"] = []
        for label, points in clouds:
            try:
                mesh = mesh_object(points, frame.T_world_camera, self.mesh_params,
                                   pipeline=self.mesh_pipeline)
            except BadInput as exc:
                report.setdefault("mesh_errors", []).append("%s: %s" % (label, exc))
                continue
            key = "bystander_%d" % len(meshes)
            meshes[key] = (np.asarray(mesh.vertices_world, float),
                           np.asarray(mesh.triangles, np.int64))
            report["meshes"].append({"id": key, "from": label, "points": int(len(points)),
                                     "fallback": mesh.fallback})
        report["seconds"] = round(time.perf_counter() - t0, 4)
        return report, meshes
