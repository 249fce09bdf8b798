"""command_node: transcript -> ObstacleCommand.

Subscribes /safe_teleop/transcript (std_msgs/String); with the known objects (~objects, else
/safe_teleop/objects: a list of {name, description, synonyms, color} or names, re-read for
every command; else the objects of ~objects_file, a YAML file read at start) and
its own dialogue state (what is avoided, what "it" is), publishes
/safe_teleop/obstacle_command (safe_teleop_msgs/ObstacleCommand, raw = the parser's JSON).
A failing or garbage LLM answer is logged and the lexicon answers instead. A command the
confidence gate (~confidence, speech/confidence.py) refuses — a singular phrase that fits
several objects, a clause not understood — is not published and changes no state: ~status gets
``not_understood`` with "did not understand, please repeat". Status and errors as JSON on
~status. Parameters: config/command.yaml.

The topics are set up before the parser and its resolver load (seconds): a transcript that
arrives meanwhile waits in the subscriber's queue (10) and is parsed once ``ready`` is on
~status, instead of being lost because nobody was subscribed yet.
"""

import json
import threading
import time
from typing import Any, Dict, List, Sequence

import rospy
from std_msgs.msg import String

from safe_teleop.errors import BadInput
from safe_teleop.parsing import CommandParser, ParserConfig, known_objects
from safe_teleop.parsing.objects_file import load_objects_file
from safe_teleop.speech.confidence import MESSAGE, GateConfig, command_verdict
from safe_teleop_msgs.msg import ObstacleCommand


def objects_param(file_objects: Sequence[Any] = ()) -> List[Any]:
    """The known objects: ~objects, else /safe_teleop/objects, else ``file_objects`` (those of
    ~objects_file).

    Raises BadInput when the parameter is not a list, OSError when the master is unreachable.
    """
    spec = rospy.get_param("~objects", None)
    if spec is None:
        spec = rospy.get_param("/safe_teleop/objects", None)
    if spec is None:
        return list(file_objects)
    if not isinstance(spec, (list, tuple)):
        raise BadInput("known objects must be a list of names or {name, description}, not %s"
                       % type(spec).__name__)
    return list(spec)


class CommandNode:
    def __init__(self) -> None:
        self._ready = threading.Event()  # set once the parser (and its resolver) is loaded
        # Topics first, the slow load after: a subscriber that connects while the node loads is
        # connected by the time the first command is published, and no transcript is missed.
        self.pub = rospy.Publisher("/safe_teleop/obstacle_command", ObstacleCommand,
                                   queue_size=10)
        self.status_pub = rospy.Publisher("~status", String, queue_size=10, latch=True)
        rospy.Subscriber("/safe_teleop/transcript", String, self._on_transcript, queue_size=10)
        config = ParserConfig(backend=rospy.get_param("~backend", "lexicon"),
                              openai=dict(rospy.get_param("~openai", {}) or {}),
                              llama=dict(rospy.get_param("~llama", {}) or {}),
                              resolver=str(rospy.get_param("~resolver", "auto")),
                              semantic=dict(rospy.get_param("~semantic", {}) or {}))
        path = str(rospy.get_param("~objects_file", "") or "")
        self.file_objects = load_objects_file(path) if path else []
        if path:
            rospy.loginfo("command_node: %d objects in %s", len(self.file_objects), path)
        self.parser = CommandParser(known_objects(objects_param(self.file_objects)), config)
        if self.parser.resolver is not None:
            t0 = time.perf_counter()
            self.parser.resolver.scores("warm up", self.parser.objects or
                                        known_objects(["warm up"]))
            rospy.loginfo("command_node: semantic resolver ready in %.2f s",
                          time.perf_counter() - t0)
        self.parser.state.active = list(rospy.get_param("~active", []) or [])
        confidence = rospy.get_param("~confidence", {}) or {}
        if not isinstance(confidence, dict):
            raise BadInput("~confidence must be a mapping of gate settings")
        self.gate = GateConfig.from_dict(confidence)
        self._ready.set()
        self._status("ready", backend=config.backend,
                     resolver="semantic" if self.parser.resolver is not None else "lexicon",
                     objects=[o.name for o in self.parser.objects])

    def _status(self, event: str, **fields: Any) -> None:
        fields["event"] = event
        self.status_pub.publish(String(data=json.dumps(fields)))

    def _refresh_objects(self) -> None:
        """Re-read the known objects; on a bad parameter or no master keep the previous set."""
        try:
            self.parser.set_objects(objects_param(self.file_objects))
        except (BadInput, OSError, rospy.ROSException) as exc:
            rospy.logwarn("command_node: known objects not updated (%s); keeping the previous %d",
                          exc, len(self.parser.objects))
            self._status("objects_kept", message=str(exc),
                         objects=[o.name for o in self.parser.objects])

    def _on_transcript(self, msg: String) -> None:
        # rospy's callback thread: a transcript from before the parser loaded waits for it
        while not self._ready.wait(0.5):
            if rospy.is_shutdown():
                return
        text = msg.data
        if not text.strip():
            rospy.loginfo("command_node: empty transcript ignored")
            return
        self._refresh_objects()
        before = (list(self.parser.state.active), list(self.parser.state.last))
        try:
            result = self.parser.parse(text)
        except BadInput as exc:
            rospy.logwarn("command_node: %r dropped: %s", text[:200], exc)
            self._status("error", message=str(exc))
            return
        verdict = command_verdict(result.extra, self.gate)
        if not verdict.accepted and (result.enable or result.disable):
            self.parser.state.active, self.parser.state.last = before   # nothing happened
            rospy.logwarn("command_node: %r refused (%s): %s", text,
                          "; ".join(verdict.reasons), MESSAGE)
            self._status("not_understood", transcript=text, message=MESSAGE,
                         reasons=verdict.reasons, enable=result.enable,
                         disable=result.disable)
            return
        if result.error:
            rospy.logwarn("command_node: %s; the lexicon answered instead", result.error)
        if not result.enable and not result.disable:
            rospy.loginfo("command_node: %r names no object", text)
            self._status("no_command", transcript=text)
            return
        cmd = ObstacleCommand(transcript=text, enable=result.enable, disable=result.disable,
                              backend=result.backend, raw=result.raw)
        cmd.header.stamp = rospy.Time.now()
        self.pub.publish(cmd)
        info: Dict[str, Any] = result.as_dict()
        info["active"] = list(self.parser.state.active)
        info["grounding"] = result.extra.get("grounding", [])
        self._status("command", **info)
        rospy.loginfo("command_node: %r -> enable %s disable %s (%s, %.1f ms)", text,
                      result.enable, result.disable, result.backend, result.seconds * 1000.0)


def main() -> None:
    rospy.init_node("command_node")
    try:
        CommandNode()
    except BadInput as exc:
        rospy.logfatal("command_node: %s", exc)
        raise SystemExit(2) from None
    rospy.spin()
