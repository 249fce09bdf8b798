# Spoken-command DEVELOPMENT set (issue 17c): used to choose decoding settings and to set the
# confidence gate's thresholds. Other sentences, voices and rates than the frozen evaluation set
# (tests/data/speech/commands.yaml, never used to choose anything). Expected enable/disable are
# written from each command's intent. Same format as commands.yaml (voices: each also spoken with
# the `+variant` listed in `variants`).
objects:
  - {name: ketchup, description: red sauce bottle}
  - {name: mustard, description: yellow sauce bottle}
  - {name: yellow box}
  - {name: gray box}
  - {name: mug, description: blue coffee cup}
  - {name: banana}
  - {name: drill, description: yellow power tool}
voices:            # espeak-ng voice per language
  en: en         # British English (gmw/en; "en-gb+f3" silently ignores the variant, "en+f3" does not)
  es: es-419
  fr: fr-be
  it: it
variants: [f3]     # each voice is also spoken as voice+f3 (the eval set uses +m3)
rates: [150, 190]  # words per minute (the eval set uses 130 and 170)
commands:
  en:
    - {text: "watch out for the banana", enable: [banana], disable: []}
    - {text: "forget the drill", active: [drill], enable: [], disable: [drill]}
    - {text: "don't hit the mustard", enable: [mustard], disable: []}
    - {text: "keep away from the gray box and the drill", enable: [gray box, drill], disable: []}
    - {text: "stop avoiding the mug", active: [mug], enable: [], disable: [mug]}
    - {text: "avoid the banana and remove the ketchup", active: [ketchup], enable: [banana], disable: [ketchup]}
    - {text: "you may touch the yellow box", active: [yellow box], enable: [], disable: [yellow box]}
    - {text: "add collision for the drill", enable: [drill], disable: []}
    - {text: "avoid the blue bowl", enable: [blue bowl], disable: []}   # a new object: kept as spoken for grounding
  es:
    - {text: "evita el plátano", enable: [banana], disable: []}
    - {text: "quita el taladro", active: [drill], enable: [], disable: [drill]}
    - {text: "no choques con la mostaza", enable: [mustard], disable: []}
    - {text: "evita la caja gris y el taladro", enable: [gray box, drill], disable: []}
    - {text: "deja de evitar la taza", active: [mug], enable: [], disable: [mug]}
    - {text: "evita el plátano y quita el ketchup", active: [ketchup], enable: [banana], disable: [ketchup]}
    - {text: "puedes tocar la caja amarilla", active: [yellow box], enable: [], disable: [yellow box]}
    - {text: "añade colisión para el taladro", enable: [drill], disable: []}
    - {text: "evita la pelota roja", enable: [pelota roja], disable: []}
  fr:
    - {text: "évite la banane", enable: [banana], disable: []}
    - {text: "enlève la perceuse", active: [drill], enable: [], disable: [drill]}
    - {text: "ne heurte pas la moutarde", enable: [mustard], disable: []}
    - {text: "évite la boîte grise et la perceuse", enable: [gray box, drill], disable: []}
    - {text: "arrête d'éviter la tasse", active: [mug], enable: [], disable: [mug]}
    - {text: "évite la banane et enlève le ketchup", active: [ketchup], enable: [banana], disable: [ketchup]}
    - {text: "tu peux toucher la boîte jaune", active: [yellow box], enable: [], disable: [yellow box]}
    - {text: "ajoute une collision pour la perceuse", enable: [drill], disable: []}
    - {text: "évite le verre", enable: [verre], disable: []}
  it:
    - {text: "evita la banana", enable: [banana], disable: []}
    - {text: "togli il trapano", active: [drill], enable: [], disable: [drill]}
    - {text: "non colpire la senape", enable: [mustard], disable: []}
    - {text: "evita la scatola grigia e il trapano", enable: [gray box, drill], disable: []}
    - {text: "smetti di evitare la tazza", active: [mug], enable: [], disable: [mug]}
    - {text: "evita la banana e togli il ketchup", active: [ketchup], enable: [banana], disable: [ketchup]}
    - {text: "puoi toccare la scatola gialla", active: [yellow box], enable: [], disable: [yellow box]}
    - {text: "aggiungi la collisione per il trapano", enable: [drill], disable: []}
    - {text: "evita il bicchiere", enable: [bicchiere], disable: []}
