"""``wire(msg)``: a ROS message as a subscriber receives it (serialized, then deserialized by
genpy), for codec tests without a ROS master."""

import io


def wire(msg):
    buf = io.BytesIO()
    msg.serialize(buf)
    out = type(msg)()
    out.deserialize(buf.getvalue())
    return out
