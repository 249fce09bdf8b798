# What the operator asked for by voice, as parsed by command_node.
Header header

# The words the parser read (ASR output).
string transcript

# Objects to start avoiding: canonical names of known objects, or new noun phrases as spoken.
string[] enable

# Objects to stop avoiding (canonical names).
string[] disable

# Parser backend that produced this command ("lexicon", "openai", "llama_cpp", ...).
string backend

# The parser's JSON output, verbatim: {"enable": [...], "disable": [...]}.
string raw
