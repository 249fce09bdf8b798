# command_node (private ~ parameters). Transcript -> ObstacleCommand.
backend: lexicon           # parser: lexicon (embedded, offline) | openai (chat endpoint) | llama_cpp
active: []                 # names avoided at start (dialogue state), oldest first
# objects: known objects; when absent, the global /safe_teleop/objects is used (re-read per command)
#   - {name: ketchup, description: red sauce bottle}
objects_file: ""           # YAML file of known objects (config/objects.yaml format), used when neither is set
resolver: auto             # object phrases the lexicon cannot resolve: auto (semantic if installed) | semantic | lexicon
confidence: {}             # confidence gate (docs/voice.md): {enabled, refuse_ambiguous, refuse_skipped, min_fuzzy}; a refused command is not published
semantic: {}               # semantic resolver: threshold, margin (cosine; defaults calibrated on the dev set), model (use_m3)
openai:                    # OpenAI-compatible endpoint (Ollama / llama.cpp server / vLLM)
  base_url: http://127.0.0.1:11434/v1   # up to and including /v1
  model: llama3:8b         # model name on that server
  api_key: ""              # sent as a Bearer token when not empty
  timeout_s: 10.0          # per request (s); on timeout the lexicon answers
  temperature: 0.0         # sampling temperature (unitless)
  max_tokens: 200          # longest answer (tokens)
  response_format: json_schema   # json_schema (constrained) | json_object | none
llama:                     # in-process GGUF through llama-cpp-python (optional package)
  model_path: ""           # .gguf file
  n_ctx: 2048              # context (tokens)
  n_threads: 0             # CPU threads (0 = llama.cpp's default)
  max_tokens: 200          # longest answer (tokens)
  temperature: 0.0         # sampling temperature (unitless)
