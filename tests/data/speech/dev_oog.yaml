# Spoken DEVELOPMENT set, English, out-of-grammar phrasings (session 3, issue 17): sentences
# whose frame the pocketsphinx JSGF grammar does not hold. A command must come out right or
# not at all ("not understood"); a sentence that is not an obstacle command must give no
# command (enable and disable empty). Used to choose the pocketsphinx rejection path; never the
# evaluation set (tests/data/speech/commands.yaml). Same format as dev.yaml.
objects:
  - {name: ketchup, description: red sauce bottle}
  - {name: mustard, description: yellow sauce bottle}
  - {name: yellow box}
  - {name: gray box}
  - {name: mug, description: blue coffee cup}
  - {name: banana}
  - {name: drill, description: yellow power tool}
voices:
  en: en-us
variants: [f3]
rates: [150, 185]
commands:
  en:
    - {text: "do not hit the banana", enable: [banana], disable: []}
    - {text: "add collision for the ketchup", enable: [ketchup], disable: []}
    - {text: "you can touch the drill now", active: [drill], enable: [], disable: [drill]}
    - {text: "stay clear of the mustard", enable: [mustard], disable: []}
    - {text: "the gray box is an obstacle", enable: [gray box], disable: []}
    - {text: "pick up the banana", enable: [], disable: []}
    - {text: "open the gripper please", enable: [], disable: []}
    - {text: "what time is it", enable: [], disable: []}
    - {text: "hand me the drill", enable: [], disable: []}
    - {text: "move closer to the yellow box", enable: [], disable: []}
