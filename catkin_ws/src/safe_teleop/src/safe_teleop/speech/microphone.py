"""Microphone input through sounddevice (PortAudio), optional: imported only when used."""

from typing import Any, Callable, Optional

import numpy as np

from safe_teleop.errors import BadInput


def open_input(rate_hz: int, on_chunk: Callable[[np.ndarray], None],
               device: Optional[Any] = None, block_s: float = 0.05) -> Any:
    """Start a mono 16-bit input stream calling ``on_chunk(float32 samples)`` every
    ``block_s`` seconds; returns the stream (``stop()``/``close()`` it). BadInput when
    sounddevice or the PortAudio library is missing or the device cannot be opened."""
    try:
        import sounddevice
    except (ImportError, OSError) as exc:
        raise BadInput("microphone input needs sounddevice and the PortAudio library "
                       "(pip install sounddevice; apt-get install libportaudio2): %s"
                       % exc) from None

    def callback(indata: np.ndarray, frames: int, when: Any, status: Any) -> None:
        on_chunk(indata[:, 0].astype(np.float32) / 32768.0)

    try:
        stream = sounddevice.InputStream(samplerate=rate_hz, channels=1, dtype="int16",
                                         blocksize=max(1, int(rate_hz * block_s)),
                                         device=device, callback=callback)
        stream.start()
    except Exception as exc:  # PortAudioError, ValueError for a bad device
        raise BadInput("cannot open microphone %r at %d Hz: %s" % (device, rate_hz, exc)) \
            from None
    return stream
