# EVALUATION set of the command parser (frozen). Written before the parser changes it measures,
# from the intent of each command (what an operator means), never from a parser's output, and
# never edited to make a parser pass. The development set is suite.yaml (kept apart).
# Compared as sets. Fields as in suite.yaml, plus `objects`: the name of an entry of
# `object_sets` (default: `objects`). Object set `names` gives the objects by name only, so
# description-level phrases ("coffee cup" for the mug) must be understood, not looked up.
# Expected semantics: "add/enable collision (avoidance) for X", "X as an obstacle", "don't hit X",
# "keep away from X" = enable X (start avoiding); "disable collision for X", "no more collision
# for X", "you can touch X (now)" = disable X (stop avoiding).
objects:
  - {name: ketchup, description: red sauce bottle}
  - {name: mustard, description: yellow sauce bottle}
  - {name: mug, description: blue coffee cup}
  - {name: drill, description: yellow power tool}
  - {name: cereal box, description: cardboard box of cornflakes}
  - {name: water bottle, description: clear plastic bottle of water}
  - {name: screwdriver, description: hand tool with a red handle}
  - {name: plant, description: potted green plant}
  - {name: laptop, description: grey laptop computer}
  - {name: support_surface, description: the table the objects stand on}
object_sets:
  names: [ketchup, mustard, mug, drill, banana, sponge, stapler, tennis ball, scissors]
cases:
  # --- en: collision frames ---
  - {text: "add collision for the mug", enable: [mug], disable: [], tags: [en, frame]}
  - {text: "add collision for the water bottle", enable: [water bottle], disable: [], tags: [en, frame]}
  - {text: "please add collision for the cereal box", enable: [cereal box], disable: [], tags: [en, frame]}
  - {text: "add a collision for the laptop", enable: [laptop], disable: [], tags: [en, frame]}
  - {text: "add collisions for the screwdriver", enable: [screwdriver], disable: [], tags: [en, frame]}
  - {text: "disable collision for the mug", active: [mug, drill], enable: [], disable: [mug], tags: [en, frame]}
  - {text: "disable collisions for the plant", active: [plant], enable: [], disable: [plant], tags: [en, frame]}
  - {text: "disable the collision for the ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [en, frame]}
  - {text: "no more collision for the drill", active: [drill, mug], enable: [], disable: [drill], tags: [en, frame]}
  - {text: "no more collisions for the laptop", active: [laptop], enable: [], disable: [laptop], tags: [en, frame]}
  - {text: "enable collision avoidance for the mustard", enable: [mustard], disable: [], tags: [en, frame]}
  - {text: "enable collision avoidance for water bottle", enable: [water bottle], disable: [], tags: [en, frame]}
  - {text: "enable collision checking for the plant", enable: [plant], disable: [], tags: [en, frame]}
  - {text: "disable collision avoidance for the cereal box", active: [cereal box], enable: [], disable: [cereal box], tags: [en, frame]}
  - {text: "turn on collision avoidance for the laptop", enable: [laptop], disable: [], tags: [en, frame]}
  - {text: "turn off collision avoidance for the drill", active: [drill], enable: [], disable: [drill], tags: [en, frame]}
  - {text: "add the mug as an obstacle", enable: [mug], disable: [], tags: [en, frame]}
  - {text: "add the screwdriver as an obstacle", enable: [screwdriver], disable: [], tags: [en, frame]}
  - {text: "treat the plant as an obstacle", enable: [plant], disable: [], tags: [en, frame]}
  - {text: "mark the laptop as an obstacle", enable: [laptop], disable: [], tags: [en, frame]}
  - {text: "the water bottle is an obstacle", enable: [water bottle], disable: [], tags: [en, frame]}
  - {text: "the ketchup is not an obstacle anymore", active: [ketchup], enable: [], disable: [ketchup], tags: [en, frame, negation]}
  - {text: "don't hit the laptop", enable: [laptop], disable: [], tags: [en, frame, negation]}
  - {text: "do not hit the cereal box", enable: [cereal box], disable: [], tags: [en, frame, negation]}
  - {text: "don't bump into the plant", enable: [plant], disable: [], tags: [en, frame, negation]}
  - {text: "don't crash into the water bottle", enable: [water bottle], disable: [], tags: [en, frame, negation]}
  - {text: "keep away from the screwdriver", enable: [screwdriver], disable: [], tags: [en, frame]}
  - {text: "keep away from mustard", enable: [mustard], disable: [], tags: [en, frame]}
  - {text: "stay away from the laptop", enable: [laptop], disable: [], tags: [en, frame]}
  - {text: "you can touch the mug now", active: [mug], enable: [], disable: [mug], tags: [en, frame]}
  - {text: "you can touch the plant", active: [plant, laptop], enable: [], disable: [plant], tags: [en, frame]}
  - {text: "you may touch the table", active: [support_surface], enable: [], disable: [support_surface], tags: [en, frame, support]}
  - {text: "it's okay to touch the cereal box", active: [cereal box], enable: [], disable: [cereal box], tags: [en, frame]}
  - {text: "don't touch the table", enable: [support_surface], disable: [], tags: [en, frame, support, negation]}
  - {text: "add collision for the table", enable: [support_surface], disable: [], tags: [en, frame, support]}
  - {text: "no more collision for the table", active: [support_surface], enable: [], disable: [support_surface], tags: [en, frame, support]}
  # --- en: compounds with mixed verbs ---
  - {text: "add collision for the mug and you can touch the ketchup now", active: [ketchup], enable: [mug], disable: [ketchup], tags: [en, compound]}
  - {text: "keep away from the drill but disable collision for the mustard", active: [mustard], enable: [drill], disable: [mustard], tags: [en, compound]}
  - {text: "don't hit the laptop and no more collision for the plant", active: [plant], enable: [laptop], disable: [plant], tags: [en, compound]}
  - {text: "add the cereal box as an obstacle then remove the mug", active: [mug], enable: [cereal box], disable: [mug], tags: [en, compound]}
  - {text: "you can touch the water bottle now and add collision for the screwdriver", active: [water bottle], enable: [screwdriver], disable: [water bottle], tags: [en, compound]}
  - {text: "enable collision avoidance for the ketchup and the mustard", enable: [ketchup, mustard], disable: [], tags: [en, compound]}
  - {text: "disable collision for everything", active: [mug, plant], enable: [], disable: [mug, plant], tags: [en, all]}
  - {text: "add collision for all objects", objects: names, enable: [ketchup, mustard, mug, drill, banana, sponge, stapler, tennis ball, scissors], disable: [], tags: [en, all, names]}
  # --- en: description-level phrases, objects given by name only ---
  - {text: "add collision for the coffee cup", objects: names, enable: [mug], disable: [], tags: [en, names, description]}
  - {text: "keep away from the tomato sauce", objects: names, enable: [ketchup], disable: [], tags: [en, names, description]}
  - {text: "don't hit the power tool", objects: names, enable: [drill], disable: [], tags: [en, names, description]}
  - {text: "add the yellow fruit as an obstacle", objects: names, enable: [banana], disable: [], tags: [en, names, description]}
  - {text: "you can touch the cup now", objects: names, active: [mug], enable: [], disable: [mug], tags: [en, names, description]}
  - {text: "disable collision for the ball", objects: names, active: [tennis ball], enable: [], disable: [tennis ball], tags: [en, names, description]}
  - {text: "keep away from the catch up", objects: names, enable: [ketchup], disable: [], tags: [en, names, mishearing]}
  - {text: "add collision for the mustered", objects: names, enable: [mustard], disable: [], tags: [en, names, mishearing]}
  - {text: "don't hit the staple her", objects: names, enable: [stapler], disable: [], tags: [en, names, mishearing]}
  - {text: "no more collision for the tennis bowl", objects: names, active: [tennis ball], enable: [], disable: [tennis ball], tags: [en, names, mishearing]}
  - {text: "avoid the sizzors", objects: names, enable: [scissors], disable: [], tags: [en, names, mishearing]}
  # --- es ---
  - {text: "añade colisión para la taza", enable: [mug], disable: [], tags: [es, frame]}
  - {text: "añade una colisión para la botella de agua", enable: [water bottle], disable: [], tags: [es, frame]}
  - {text: "desactiva la colisión para el ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [es, frame]}
  - {text: "no más colisión para la mostaza", active: [mustard], enable: [], disable: [mustard], tags: [es, frame]}
  - {text: "activa la evitación de colisiones para el taladro", enable: [drill], disable: [], tags: [es, frame]}
  - {text: "añade la planta como obstáculo", enable: [plant], disable: [], tags: [es, frame]}
  - {text: "no choques con el portátil", enable: [laptop], disable: [], tags: [es, frame, negation]}
  - {text: "no golpees la taza", enable: [mug], disable: [], tags: [es, frame, negation]}
  - {text: "mantente alejado del destornillador", enable: [screwdriver], disable: [], tags: [es, frame]}
  - {text: "ya puedes tocar la taza", active: [mug], enable: [], disable: [mug], tags: [es, frame]}
  - {text: "puedes tocar la planta ahora", active: [plant], enable: [], disable: [plant], tags: [es, frame]}
  - {text: "puedes tocar la mesa", active: [support_surface], enable: [], disable: [support_surface], tags: [es, frame, support]}
  - {text: "añade colisión para la taza y ya puedes tocar el ketchup", active: [ketchup], enable: [mug], disable: [ketchup], tags: [es, compound]}
  - {text: "no choques con el taladro pero desactiva la colisión para la mostaza", active: [mustard], enable: [drill], disable: [mustard], tags: [es, compound]}
  - {text: "añade la caja de cereales como obstáculo", enable: [cereal box], disable: [], tags: [es, frame]}
  - {text: "añade colisión para la taza de café", objects: names, enable: [mug], disable: [], tags: [es, names, description]}
  - {text: "aléjate de la salsa de tomate", objects: names, enable: [ketchup], disable: [], tags: [es, names, description]}
  - {text: "desactiva la colisión para la pelota", objects: names, active: [tennis ball], enable: [], disable: [tennis ball], tags: [es, names, description]}
  - {text: "no choques con las tijeras", objects: names, enable: [scissors], disable: [], tags: [es, names, description]}
  # --- fr ---
  - {text: "ajoute une collision pour la tasse", enable: [mug], disable: [], tags: [fr, frame]}
  - {text: "ajoute la collision pour la bouteille d'eau", enable: [water bottle], disable: [], tags: [fr, frame]}
  - {text: "désactive la collision pour le ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [fr, frame]}
  - {text: "plus de collision pour la moutarde", active: [mustard], enable: [], disable: [mustard], tags: [fr, frame]}
  - {text: "active l'évitement de collision pour la perceuse", enable: [drill], disable: [], tags: [fr, frame]}
  - {text: "ajoute la plante comme obstacle", enable: [plant], disable: [], tags: [fr, frame]}
  - {text: "ne heurte pas l'ordinateur portable", enable: [laptop], disable: [], tags: [fr, frame, negation]}
  - {text: "ne cogne pas la tasse", enable: [mug], disable: [], tags: [fr, frame, negation]}
  - {text: "reste loin du tournevis", enable: [screwdriver], disable: [], tags: [fr, frame]}
  - {text: "tu peux toucher la tasse maintenant", active: [mug], enable: [], disable: [mug], tags: [fr, frame]}
  - {text: "tu peux toucher la plante", active: [plant], enable: [], disable: [plant], tags: [fr, frame]}
  - {text: "tu peux toucher la table", active: [support_surface], enable: [], disable: [support_surface], tags: [fr, frame, support]}
  - {text: "ajoute une collision pour la tasse et tu peux toucher le ketchup", active: [ketchup], enable: [mug], disable: [ketchup], tags: [fr, compound]}
  - {text: "ne heurte pas la perceuse mais désactive la collision pour la moutarde", active: [mustard], enable: [drill], disable: [mustard], tags: [fr, compound]}
  - {text: "ajoute la boîte de céréales comme obstacle", enable: [cereal box], disable: [], tags: [fr, frame]}
  - {text: "ajoute une collision pour la tasse à café", objects: names, enable: [mug], disable: [], tags: [fr, names, description]}
  - {text: "reste loin de la sauce tomate", objects: names, enable: [ketchup], disable: [], tags: [fr, names, description]}
  - {text: "désactive la collision pour la balle", objects: names, active: [tennis ball], enable: [], disable: [tennis ball], tags: [fr, names, description]}
  - {text: "ne heurte pas les ciseaux", objects: names, enable: [scissors], disable: [], tags: [fr, names, description]}
  # --- it ---
  - {text: "aggiungi la collisione per la tazza", enable: [mug], disable: [], tags: [it, frame]}
  - {text: "aggiungi una collisione per la bottiglia d'acqua", enable: [water bottle], disable: [], tags: [it, frame]}
  - {text: "disattiva la collisione per il ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [it, frame]}
  - {text: "niente più collisioni per la senape", active: [mustard], enable: [], disable: [mustard], tags: [it, frame]}
  - {text: "attiva l'evitamento delle collisioni per il trapano", enable: [drill], disable: [], tags: [it, frame]}
  - {text: "aggiungi la pianta come ostacolo", enable: [plant], disable: [], tags: [it, frame]}
  - {text: "non colpire il portatile", enable: [laptop], disable: [], tags: [it, frame, negation]}
  - {text: "non urtare la tazza", enable: [mug], disable: [], tags: [it, frame, negation]}
  - {text: "stai lontano dal cacciavite", enable: [screwdriver], disable: [], tags: [it, frame]}
  - {text: "ora puoi toccare la tazza", active: [mug], enable: [], disable: [mug], tags: [it, frame]}
  - {text: "puoi toccare la pianta", active: [plant], enable: [], disable: [plant], tags: [it, frame]}
  - {text: "puoi toccare il tavolo", active: [support_surface], enable: [], disable: [support_surface], tags: [it, frame, support]}
  - {text: "aggiungi la collisione per la tazza e puoi toccare il ketchup", active: [ketchup], enable: [mug], disable: [ketchup], tags: [it, compound]}
  - {text: "non colpire il trapano ma disattiva la collisione per la senape", active: [mustard], enable: [drill], disable: [mustard], tags: [it, compound]}
  - {text: "aggiungi la scatola di cereali come ostacolo", enable: [cereal box], disable: [], tags: [it, frame]}
  - {text: "aggiungi la collisione per la tazza da caffè", objects: names, enable: [mug], disable: [], tags: [it, names, description]}
  - {text: "stai lontano dalla salsa di pomodoro", objects: names, enable: [ketchup], disable: [], tags: [it, names, description]}
  - {text: "disattiva la collisione per la palla", objects: names, active: [tennis ball], enable: [], disable: [tennis ball], tags: [it, names, description]}
  - {text: "non colpire le forbici", objects: names, enable: [scissors], disable: [], tags: [it, names, description]}
