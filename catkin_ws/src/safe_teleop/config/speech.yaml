# speech_node (private ~ parameters). Push-to-talk speech to text.
backend: pocketsphinx      # ASR backend: pocketsphinx (embedded, offline, English) | faster_whisper (optional, multilingual) | whisper
source: topic              # audio from: topic (/safe_teleop/audio, std_msgs/Int16MultiArray) | microphone
audio_rate_hz: 16000       # sample rate of the audio topic / microphone (Hz)
trigger: ptt               # ptt: record while /safe_teleop/ptt is true | vad: speech starts/ends it
max_seconds: 15.0          # longest utterance kept (s); later audio is dropped
language: ""               # "" = the backend's default; auto or an ISO 639-1 code (whisper)
warm_up: true              # decode one second of silence at start so the first command is fast
device: ""                 # microphone: PortAudio device name or index ("" = default input)
vocabulary: []             # extra phrases to recognise (besides ~objects / /safe_teleop/objects)
objects_file: ""           # YAML file of known objects (config/objects.yaml format), used when neither ~objects nor /safe_teleop/objects is set
confidence: {}             # confidence gate (docs/voice.md): {enabled, min_avg_logprob, max_no_speech_prob, ...}; a refused transcript is not published ("did not understand, please repeat" on ~status)
settings:                  # backend settings (see docs/voice.md)
  search: grammar          # pocketsphinx: grammar (objects + verbs) | lm (general English)
  pad_s: 0.3               # pocketsphinx: dithered silence added each side (s)
  bestpath: false          # pocketsphinx: lattice rescoring (up to ~0.4 s more latency)
  wip: 0.02                # pocketsphinx: word insertion penalty (probability, (0, 1]; lower = fewer extra words)
# faster_whisper example (bash scripts/setup.sh --whisper; docs/voice.md):
# backend: faster_whisper
# language: es             # or auto (detected)
# settings: {prompt: true, beam_size: 1, compute_type: int8, cpu_threads: 2}
# whisper example:
# backend: whisper
# settings: {model: /models/whisper-small, language: auto, max_new_tokens: 64, num_threads: 4}
