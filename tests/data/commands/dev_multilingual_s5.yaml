# DEVELOPMENT cases for the es/fr/it (and a few en) grammar, session 5 (issue 17): written before
# any parser change of this session, with new objects (none of the earlier dev sets'). Failure
# kinds of the issue in each language: the collision frame for both intents ("add / disable /
# no more collision for ..."), "add ... as an obstacle", "everything except", negation, mixed
# compounds, clitic pronouns for "it" (with `last`), description-level phrases with the objects
# given by name only (`objects: names`), and ASR-style mishearings (split or clipped words).
# Expected sets written from each command's intent. The frozen eval set stays eval.yaml.
objects:
  - {name: stapler, description: black office stapler}
  - {name: teapot, description: white porcelain teapot}
  - {name: screwdriver, description: red screwdriver}
  - {name: tennis ball, description: yellow tennis ball}
  - {name: lemon, description: fresh lemon}
  - {name: wine glass, description: glass for wine}
  - {name: cutting board, description: wooden cutting board}
  - {name: laptop, description: silver laptop computer}
object_sets:
  names: [stapler, teapot, screwdriver, tennis ball, lemon, wine glass, cutting board, laptop]
cases:
  # --- es ---
  - {text: "añade colisión para la tetera", enable: [teapot], disable: [], tags: [es, frame]}
  - {text: "desactiva la colisión para el limón", active: [lemon], enable: [], disable: [lemon], tags: [es, frame]}
  - {text: "sin colisión para la grapadora", active: [stapler], enable: [], disable: [stapler], tags: [es, frame]}
  - {text: "activa la evitación de colisiones para el destornillador", enable: [screwdriver], disable: [], tags: [es, frame]}
  - {text: "añade la tabla de cortar como obstáculo", enable: [cutting board], disable: [], tags: [es, obstacle]}
  - {text: "no golpees la copa de vino", enable: [wine glass], disable: [], tags: [es, contact]}
  - {text: "aléjate del portátil", enable: [laptop], disable: [], tags: [es, distance]}
  - {text: "ahora puedes tocar la pelota de tenis", active: [tennis ball], enable: [], disable: [tennis ball], tags: [es, permit]}
  - {text: "evita todo excepto el limón", enable: [stapler, teapot, screwdriver, tennis ball, wine glass, cutting board, laptop], disable: [], tags: [es, all, negation]}
  - {text: "quita todo salvo la tetera", active: [teapot, stapler, laptop], enable: [], disable: [stapler, laptop], tags: [es, all, negation]}
  - {text: "evita el destornillador y quita la pelota de tenis", active: [tennis ball], enable: [screwdriver], disable: [tennis ball], tags: [es, compound]}
  - {text: "evítala", last: [teapot], enable: [teapot], disable: [], tags: [es, clitic]}
  - {text: "no lo toques", last: [laptop], enable: [laptop], disable: [], tags: [es, clitic, contact]}
  - {text: "no evites más el limón", active: [lemon], enable: [], disable: [lemon], tags: [es, negation]}
  - {text: "evita la fruta amarilla", objects: names, enable: [lemon], disable: [], tags: [es, names]}
  - {text: "quita el ordenador", objects: names, active: [laptop], enable: [], disable: [laptop], tags: [es, names]}
  - {text: "evita la grapa dora", enable: [stapler], disable: [], tags: [es, mishearing]}
  - {text: "evita el destornillado", enable: [screwdriver], disable: [], tags: [es, mishearing]}
  # --- fr ---
  - {text: "ajoute une collision pour la théière", enable: [teapot], disable: [], tags: [fr, frame]}
  - {text: "désactive la collision pour le citron", active: [lemon], enable: [], disable: [lemon], tags: [fr, frame]}
  - {text: "plus de collision pour l'agrafeuse", active: [stapler], enable: [], disable: [stapler], tags: [fr, frame]}
  - {text: "active l'évitement de collision pour le tournevis", enable: [screwdriver], disable: [], tags: [fr, frame]}
  - {text: "ajoute la planche à découper comme obstacle", enable: [cutting board], disable: [], tags: [fr, obstacle]}
  - {text: "ne touche pas le verre à vin", enable: [wine glass], disable: [], tags: [fr, contact]}
  - {text: "reste loin de l'ordinateur portable", enable: [laptop], disable: [], tags: [fr, distance]}
  - {text: "tu peux toucher la balle de tennis maintenant", active: [tennis ball], enable: [], disable: [tennis ball], tags: [fr, permit]}
  - {text: "évite tout sauf le citron", enable: [stapler, teapot, screwdriver, tennis ball, wine glass, cutting board, laptop], disable: [], tags: [fr, all, negation]}
  - {text: "enlève tout sauf la théière", active: [teapot, stapler, laptop], enable: [], disable: [stapler, laptop], tags: [fr, all, negation]}
  - {text: "évite le tournevis et enlève la balle de tennis", active: [tennis ball], enable: [screwdriver], disable: [tennis ball], tags: [fr, compound]}
  - {text: "évite le citron mais pas la théière", active: [teapot], enable: [lemon], disable: [teapot], tags: [fr, compound, negation]}
  - {text: "évite-la", last: [teapot], enable: [teapot], disable: [], tags: [fr, clitic]}
  - {text: "ne la touche pas", last: [wine glass], enable: [wine glass], disable: [], tags: [fr, clitic, contact]}
  - {text: "n'évite plus le citron", active: [lemon], enable: [], disable: [lemon], tags: [fr, negation]}
  - {text: "évite l'outil", objects: names, enable: [screwdriver], disable: [], tags: [fr, names]}
  - {text: "enlève l'ordinateur", objects: names, active: [laptop], enable: [], disable: [laptop], tags: [fr, names]}
  - {text: "évite la grafeuse", enable: [stapler], disable: [], tags: [fr, mishearing]}
  - {text: "évite le tourne vis", enable: [screwdriver], disable: [], tags: [fr, mishearing]}
  # --- it ---
  - {text: "aggiungi collisione per la teiera", enable: [teapot], disable: [], tags: [it, frame]}
  - {text: "disattiva la collisione per il limone", active: [lemon], enable: [], disable: [lemon], tags: [it, frame]}
  - {text: "niente più collisione per la spillatrice", active: [stapler], enable: [], disable: [stapler], tags: [it, frame]}
  - {text: "attiva l'evitamento delle collisioni per il cacciavite", enable: [screwdriver], disable: [], tags: [it, frame]}
  - {text: "aggiungi il tagliere come ostacolo", enable: [cutting board], disable: [], tags: [it, obstacle]}
  - {text: "non urtare il bicchiere da vino", enable: [wine glass], disable: [], tags: [it, contact]}
  - {text: "stai lontano dal portatile", enable: [laptop], disable: [], tags: [it, distance]}
  - {text: "ora puoi toccare la pallina da tennis", active: [tennis ball], enable: [], disable: [tennis ball], tags: [it, permit]}
  - {text: "evita tutto tranne il limone", enable: [stapler, teapot, screwdriver, tennis ball, wine glass, cutting board, laptop], disable: [], tags: [it, all, negation]}
  - {text: "togli tutto tranne la teiera", active: [teapot, stapler, laptop], enable: [], disable: [stapler, laptop], tags: [it, all, negation]}
  - {text: "evita il cacciavite e togli la pallina da tennis", active: [tennis ball], enable: [screwdriver], disable: [tennis ball], tags: [it, compound]}
  - {text: "evitala", last: [teapot], enable: [teapot], disable: [], tags: [it, clitic]}
  - {text: "non toccarlo", last: [laptop], enable: [laptop], disable: [], tags: [it, clitic, contact]}
  - {text: "non evitare più il limone", active: [lemon], enable: [], disable: [lemon], tags: [it, negation]}
  - {text: "evita l'attrezzo", objects: names, enable: [screwdriver], disable: [], tags: [it, names]}
  - {text: "togli il computer", objects: names, active: [laptop], enable: [], disable: [laptop], tags: [it, names]}
  - {text: "evita il caccia vite", enable: [screwdriver], disable: [], tags: [it, mishearing]}
  - {text: "evita la spilla trice", enable: [stapler], disable: [], tags: [it, mishearing]}
  # --- en ---
  - {text: "add collision for the cutting board", enable: [cutting board], disable: [], tags: [en, frame]}
  - {text: "disable collision for the wine glass", active: [wine glass], enable: [], disable: [wine glass], tags: [en, frame]}
  - {text: "no more collision for the lemon", active: [lemon], enable: [], disable: [lemon], tags: [en, frame]}
  - {text: "enable collision avoidance for the stapler", enable: [stapler], disable: [], tags: [en, frame]}
  - {text: "add the teapot as an obstacle", enable: [teapot], disable: [], tags: [en, obstacle]}
  - {text: "avoid everything except the laptop", enable: [stapler, teapot, screwdriver, tennis ball, lemon, wine glass, cutting board], disable: [], tags: [en, all, negation]}
  - {text: "you can touch the tennis ball now", active: [tennis ball], enable: [], disable: [tennis ball], tags: [en, permit]}
  - {text: "keep away from the tea pot", enable: [teapot], disable: [], tags: [en, mishearing, distance]}
  - {text: "avoid the fruit", objects: names, enable: [lemon], disable: [], tags: [en, names]}
