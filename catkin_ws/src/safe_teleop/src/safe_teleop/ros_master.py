"""Parameters on the ROS master at ``ROS_MASTER_URI`` over its XML-RPC API, without rospy
(the CLI and the core read and write a few parameters without being a node).

``get_param`` and ``set_param`` raise ``BadInput`` when ``ROS_MASTER_URI`` is unset or the
master does not answer within ``timeout_s``; what a caller makes of that (an error, or
"no master: use the file") is the caller's choice, said at the call.
"""

import os
import socket
import xmlrpc.client
from typing import Any, Optional, Tuple

from safe_teleop.errors import BadInput


def _call(method: str, timeout_s: Optional[float], *args: Any) -> Tuple[int, str, Any]:
    uri = os.environ.get("ROS_MASTER_URI", "")
    if not uri:
        raise BadInput("ROS_MASTER_URI is not set")
    proxy = xmlrpc.client.ServerProxy(uri)
    old = socket.getdefaulttimeout()
    if timeout_s is not None:
        socket.setdefaulttimeout(timeout_s)
    try:
        return getattr(proxy, method)(*args)
    except (OSError, xmlrpc.client.Error) as exc:
        raise BadInput("no ROS master at %s: %s" % (uri, exc)) from None
    finally:
        socket.setdefaulttimeout(old)


def get_param(name: str, caller_id: str, timeout_s: float = 2.0) -> Tuple[bool, Any]:
    """(True, value) when parameter ``name`` is set on the master, (False, None) when not."""
    code, _msg, value = _call("getParam", timeout_s, caller_id, name)
    return (True, value) if code == 1 else (False, None)


def set_param(name: str, value: Any, caller_id: str, timeout_s: Optional[float] = None) -> None:
    """Set parameter ``name`` on the master (BadInput when it refuses)."""
    code, msg, _ = _call("setParam", timeout_s, caller_id, name, value)
    if code != 1:
        raise BadInput("setting %s failed: %s" % (name, msg))
