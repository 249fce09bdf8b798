"""speech_node: push-to-talk speech to text.

Records while /safe_teleop/ptt (std_msgs/Bool) is true, from audio on /safe_teleop/audio
(std_msgs/Int16MultiArray: mono 16-bit PCM samples at ~audio_rate_hz) or from the microphone
(~source: microphone, needs sounddevice + PortAudio), transcribes on release in a worker
thread and publishes /safe_teleop/transcript (std_msgs/String). Status and errors as JSON on
~status (std_msgs/String). A transcript the confidence gate (~confidence, speech/confidence.py)
refuses is not published: ~status gets ``not_understood`` with "did not understand, please
repeat" and the reasons. Parameters: config/speech.yaml.

The known objects (~objects, else /safe_teleop/objects, else the objects of ~objects_file, a
YAML file read at start) are re-read for every utterance, as command_node does: sim_node or a
perception stage may set them after this node started. The recogniser rebuilds its grammar only
when the set changed.
"""

import json
import time
from typing import Any, List

import numpy as np
import rospy
from std_msgs.msg import Bool, Int16MultiArray, String

from safe_teleop.errors import BadInput
from safe_teleop.parsing.objects_file import load_objects_file
from safe_teleop.speech import make_recognizer, microphone
from safe_teleop.speech.confidence import MESSAGE, speech_verdict
from safe_teleop.speech.config import SpeechNodeConfig
from safe_teleop.speech.session import PushToTalk, Transcriber, Utterance
from safe_teleop.speech.types import Transcript, object_specs


def objects_param(file_objects: Any = None) -> Any:
    """The known objects now: ~objects if set, else /safe_teleop/objects, else
    ``file_objects`` (those of ~objects_file; None if none of them)."""
    spec = rospy.get_param("~objects", None)
    if spec is None:
        spec = rospy.get_param("/safe_teleop/objects", None)
    if spec is None:
        spec = file_objects
    return spec


class SpeechNode:
    def __init__(self) -> None:
        params = dict(rospy.get_param("~", {}) or {})
        path = str(params.get("objects_file", "") or "")
        self.file_objects = load_objects_file(path) if path else None
        if "objects" not in params:
            params["objects"] = objects_param(self.file_objects) or []
        cfg = SpeechNodeConfig.from_dict(params)
        self.config = cfg
        self.status_pub = rospy.Publisher("~status", String, queue_size=10, latch=True)
        self.pub = rospy.Publisher("/safe_teleop/transcript", String, queue_size=10)
        settings = dict(cfg.settings)
        settings.setdefault("objects", object_specs(cfg.objects))
        self.recognizer = make_recognizer(cfg.backend, settings)
        rospy.loginfo("speech_node: %d known objects at start: %s", len(self.recognizer.objects),
                      ", ".join(self.recognizer.objects) or "none yet")
        if cfg.warm_up:
            rospy.loginfo("speech_node: %s warmed up in %.2f s", cfg.backend,
                          self.recognizer.warm_up())
        self.ptt = PushToTalk(cfg.audio_rate_hz, cfg.max_seconds, cfg.trigger)
        self.transcriber = Transcriber(self.recognizer, self._on_result, self._on_error,
                                       vocabulary=self._vocabulary,
                                       language=cfg.language or None)
        self.stream = None
        if cfg.source == "microphone":
            self.stream = microphone.open_input(cfg.audio_rate_hz, self._add,
                                                cfg.device or None)
        else:
            rospy.Subscriber("/safe_teleop/audio", Int16MultiArray, self._on_audio,
                             queue_size=200)
        rospy.Subscriber("/safe_teleop/ptt", Bool, self._on_ptt, queue_size=10)
        self._status("ready", backend=cfg.backend, source=cfg.source,
                     rate_hz=cfg.audio_rate_hz)

    def _vocabulary(self) -> List[str]:
        """Called by the transcriber before each utterance: refresh the known objects (a
        parameter-server read; the grammar is rebuilt only if they changed), then the extra
        phrases of ~vocabulary."""
        try:
            spec = objects_param(self.file_objects)
        except (OSError, rospy.ROSException) as exc:   # master gone: keep what we have
            rospy.logwarn_throttle(10.0, "speech_node: cannot read the objects: %s" % exc)
            spec = None
        if spec is not None and not isinstance(spec, list):
            rospy.logwarn_throttle(10.0, "speech_node: the objects parameter is not a list "
                                   "(%s): kept the previous objects" % type(spec).__name__)
            spec = None
        if spec is not None and self.recognizer.set_objects(spec):
            rospy.loginfo("speech_node: known objects now %s",
                          ", ".join(self.recognizer.objects) or "none")
            self._status("objects", objects=list(self.recognizer.objects))
        return [str(v) for v in self.config.vocabulary if str(v).strip()]

    def _status(self, event: str, **fields: Any) -> None:
        fields["event"] = event
        self.status_pub.publish(String(data=json.dumps(fields)))

    def _add(self, x: np.ndarray) -> None:
        try:
            done = self.ptt.add(x)
        except BadInput as exc:
            rospy.logwarn_throttle(5.0, "speech_node: audio dropped: %s" % exc)
            self._status("error", message=str(exc))
            return
        if done is not None:
            self.transcriber.submit(done)

    def _on_audio(self, msg: Int16MultiArray) -> None:
        self._add(np.asarray(msg.data, dtype=np.float32) / 32768.0)

    def _on_ptt(self, msg: Bool) -> None:
        if msg.data:
            self.ptt.press()
            self._status("recording")
            return
        utt = self.ptt.release()
        if utt is None:
            return
        self._status("transcribing", seconds=utt.samples.size / float(utt.rate_hz),
                     truncated=self.ptt.truncated)
        self.transcriber.submit(utt)

    def _on_result(self, result: Transcript, utt: Utterance) -> None:
        latency = time.monotonic() - utt.released_at
        rospy.loginfo("speech_node: %r (%s, %.0f ms after release)", result.text,
                      result.language or "?", latency * 1000.0)
        verdict = speech_verdict(result.text, result.extra, list(self.recognizer.objects),
                                 self.config.gate)
        if not verdict.accepted:
            rospy.logwarn("speech_node: %r refused (%s): %s", result.text,
                          "; ".join(verdict.reasons), MESSAGE)
            self._status("not_understood", text=result.text, message=MESSAGE,
                         reasons=verdict.reasons, language=result.language,
                         backend=result.backend, signals=_signals(result),
                         release_to_transcript_s=latency)
            return
        if result.text:
            self.pub.publish(String(data=result.text))
        self._status("transcript" if result.text else "nothing_recognised", text=result.text,
                     language=result.language,
                     backend=result.backend, seconds=result.seconds,
                     release_to_transcript_s=latency, signals=_signals(result))

    def _on_error(self, message: str, utt: Utterance) -> None:
        rospy.logwarn("speech_node: %s", message)
        self._status("error", message=message)

    def shutdown(self) -> None:
        if self.stream is not None:
            self.stream.stop()
            self.stream.close()
        self.transcriber.close()


def _signals(result: Transcript) -> Any:
    """The recogniser's confidence signals of a transcript, for ~status (no word list)."""
    return {k: v for k, v in result.extra.items() if k != "word_probs"}


def main() -> None:
    rospy.init_node("speech_node")
    try:
        node = SpeechNode()
    except BadInput as exc:
        rospy.logfatal("speech_node: %s", exc)
        raise SystemExit(2) from None
    rospy.on_shutdown(node.shutdown)
    rospy.spin()
