# Spoken-command DEVELOPMENT set, Spanish with the Castilian voice (session 3, issue 17): the
# frozen evaluation set speaks Spanish with espeak-ng `es` (Castilian, "taza" = /taθa/), the
# first dev set with `es-419` (seseo). Used to find why Spanish commands are refused and to
# choose fixes; never the evaluation set. Other sentences than tests/data/speech/commands.yaml,
# other variants (f3, m1; the eval set uses m3) and rates (145, 185; the eval set uses 130, 170).
# Expected enable/disable are written from each command's intent. Same format as dev.yaml.
objects:
  - {name: ketchup, description: red sauce bottle}
  - {name: mustard, description: yellow sauce bottle}
  - {name: yellow box}
  - {name: gray box}
  - {name: mug, description: blue coffee cup}
  - {name: banana}
  - {name: drill, description: yellow power tool}
voices:
  es: es
variants: [f3, m1]
rates: [145, 185]
commands:
  es:
    - {text: "evita la taza", enable: [mug], disable: []}
    - {text: "quita la taza", active: [mug], enable: [], disable: [mug]}
    - {text: "no choques con la taza", enable: [mug], disable: []}
    - {text: "ya puedes tocar la mostaza", active: [mustard], enable: [], disable: [mustard]}
    - {text: "deja de evitar el ketchup", active: [ketchup], enable: [], disable: [ketchup]}
    - {text: "añade colisión para la mostaza", enable: [mustard], disable: []}
    - {text: "evita la caja amarilla y el plátano", enable: [yellow box, banana], disable: []}
    - {text: "quita la caja gris", active: [gray box], enable: [], disable: [gray box]}
    - {text: "evita la mostaza y la taza", enable: [mustard, mug], disable: []}
    - {text: "puedes tocar el taladro", active: [drill], enable: [], disable: [drill]}
