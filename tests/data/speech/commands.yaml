# Spoken-command evaluation set (frozen): espeak-ng speaks each text in several voices and rates;
# the ASR transcript is scored against `text` (word error rate) and the parsed command against
# enable/disable, written here from each command's intent (never from a parser's output).
# `active`: objects avoided before the command. Used by `safe-teleop bench pipeline --stage
# speech --speech-suite tests/data/speech/commands.yaml`.
objects:
  - {name: ketchup, description: red sauce bottle}
  - {name: mustard, description: yellow sauce bottle}
  - {name: yellow box}
  - {name: gray box}
  - {name: mug, description: blue coffee cup}
voices:            # espeak-ng voice per language; each also with the +m3 variant
  en: en-us
  es: es
  fr: fr
  it: it
rates: [130, 170]  # words per minute
commands:
  en:
    - {text: "avoid the yellow box", enable: [yellow box], disable: []}
    - {text: "remove the mustard", active: [mustard], enable: [], disable: [mustard]}
    - {text: "stop avoiding the gray box", active: [gray box], enable: [], disable: [gray box]}
    - {text: "avoid the ketchup and the mug", enable: [ketchup, mug], disable: []}
    - {text: "add collision for the mug", enable: [mug], disable: []}
    - {text: "you can touch the ketchup now", active: [ketchup], enable: [], disable: [ketchup]}
  es:
    - {text: "evita la caja amarilla", enable: [yellow box], disable: []}
    - {text: "quita la mostaza", active: [mustard], enable: [], disable: [mustard]}
    - {text: "deja de evitar la caja gris", active: [gray box], enable: [], disable: [gray box]}
    - {text: "evita el ketchup y la taza", enable: [ketchup, mug], disable: []}
    - {text: "añade colisión para la taza", enable: [mug], disable: []}
    - {text: "ya puedes tocar el ketchup", active: [ketchup], enable: [], disable: [ketchup]}
  fr:
    - {text: "évite la boîte jaune", enable: [yellow box], disable: []}
    - {text: "enlève la moutarde", active: [mustard], enable: [], disable: [mustard]}
    - {text: "arrête d'éviter la boîte grise", active: [gray box], enable: [], disable: [gray box]}
    - {text: "évite le ketchup et la tasse", enable: [ketchup, mug], disable: []}
    - {text: "ajoute une collision pour la tasse", enable: [mug], disable: []}
    - {text: "tu peux toucher le ketchup", active: [ketchup], enable: [], disable: [ketchup]}
  it:
    - {text: "evita la scatola gialla", enable: [yellow box], disable: []}
    - {text: "togli la senape", active: [mustard], enable: [], disable: [mustard]}
    - {text: "smetti di evitare la scatola grigia", active: [gray box], enable: [], disable: [gray box]}
    - {text: "evita il ketchup e la tazza", enable: [ketchup, mug], disable: []}
    - {text: "aggiungi la collisione per la tazza", enable: [mug], disable: []}
    - {text: "puoi toccare il ketchup", active: [ketchup], enable: [], disable: [ketchup]}
