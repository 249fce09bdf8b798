"""Synthetic utterances with espeak-ng (Debian package), for tests, benchmarks and demos."""

import shutil
import subprocess

from safe_teleop.errors import BadInput
from safe_teleop.speech.audio import Audio, load_wav


def available() -> bool:
    return shutil.which("espeak-ng") is not None


def synthesize(text: str, voice: str = "en-us", words_per_minute: int = 140) -> Audio:
    """Speak ``text`` with espeak-ng (voice: en-us, es, fr, it, ar, ...); 22.05 kHz mono."""
    if not available():
        raise BadInput("espeak-ng is not installed (apt-get install espeak-ng)")
    try:
        wav = subprocess.run(["espeak-ng", "-v", voice, "-s", str(int(words_per_minute)),
                              "--stdout", text], check=True, capture_output=True,
                             timeout=30).stdout
    except subprocess.CalledProcessError as exc:
        raise BadInput("espeak-ng failed: %s" % exc.stderr.decode(errors="replace").strip()) \
            from None
    return load_wav(wav)
