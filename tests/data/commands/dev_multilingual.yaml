# DEVELOPMENT cases for the es/fr/it grammar (issue 17c): new objects (none of the eval set's),
# the verb frames of the issue in each language, objects given by name only (`objects: names`).
# Expected sets written from each command's intent. Used to find failure kinds while developing
# (tests/core/test_parsing_dev_multilingual.py); the frozen eval set stays eval.yaml.
objects:
  - {name: hammer, description: steel hammer with a wooden handle}
  - {name: apple, description: green apple}
  - {name: soup can, description: can of tomato soup}
  - {name: plate, description: white ceramic plate}
  - {name: remote, description: tv remote control}
  - {name: glass, description: drinking glass}
  - {name: notebook, description: spiral notebook}
object_sets:
  names: [hammer, apple, soup can, plate, remote, glass, notebook, towel, lamp]
cases:
  # --- es ---
  - {text: "añade colisión para el martillo", enable: [hammer], disable: [], tags: [es, frame]}
  - {text: "desactiva la colisión para la manzana", active: [apple], enable: [], disable: [apple], tags: [es, frame]}
  - {text: "no más colisión para el plato", active: [plate], enable: [], disable: [plate], tags: [es, frame]}
  - {text: "añade la lata de sopa como obstáculo", enable: [soup can], disable: [], tags: [es, obstacle]}
  - {text: "no choques con el vaso", enable: [glass], disable: [], tags: [es, contact]}
  - {text: "mantente alejado del mando", enable: [remote], disable: [], tags: [es, distance]}
  - {text: "puedes tocar el cuaderno ahora", active: [notebook], enable: [], disable: [notebook], tags: [es, permit]}
  - {text: "evita el martillo pero no la manzana", active: [apple], enable: [hammer], disable: [apple], tags: [es, compound]}
  - {text: "evita la herramienta", objects: names, enable: [hammer], disable: [], tags: [es, names]}
  - {text: "evita la fruta verde", objects: names, enable: [apple], disable: [], tags: [es, names]}
  - {text: "quita la toalla", objects: names, active: [towel], enable: [], disable: [towel], tags: [es, names]}
  - {text: "evita la lámpara y el vaso", objects: names, enable: [lamp, glass], disable: [], tags: [es, names, compound]}
  - {text: "no toques el plato", enable: [plate], disable: [], tags: [es, contact]}
  - {text: "el plato ya no es un obstáculo", active: [plate], enable: [], disable: [plate], tags: [es, obstacle]}
  - {text: "activa la colisión para la lata", enable: [soup can], disable: [], tags: [es, frame]}
  # --- fr ---
  - {text: "ajoute une collision pour le marteau", enable: [hammer], disable: [], tags: [fr, frame]}
  - {text: "désactive la collision pour la pomme", active: [apple], enable: [], disable: [apple], tags: [fr, frame]}
  - {text: "plus de collision pour l'assiette", active: [plate], enable: [], disable: [plate], tags: [fr, frame]}
  - {text: "ajoute la boîte de soupe comme obstacle", enable: [soup can], disable: [], tags: [fr, obstacle]}
  - {text: "ne touche pas le verre", enable: [glass], disable: [], tags: [fr, contact]}
  - {text: "reste loin de la télécommande", enable: [remote], disable: [], tags: [fr, distance]}
  - {text: "tu peux toucher le cahier maintenant", active: [notebook], enable: [], disable: [notebook], tags: [fr, permit]}
  - {text: "évite le marteau mais pas la pomme", active: [apple], enable: [hammer], disable: [apple], tags: [fr, compound]}
  - {text: "évite l'outil", objects: names, enable: [hammer], disable: [], tags: [fr, names]}
  - {text: "évite le fruit vert", objects: names, enable: [apple], disable: [], tags: [fr, names]}
  - {text: "enlève la serviette", objects: names, active: [towel], enable: [], disable: [towel], tags: [fr, names]}
  - {text: "évite la lampe et le verre", objects: names, enable: [lamp, glass], disable: [], tags: [fr, names, compound]}
  - {text: "ne heurte pas l'assiette", enable: [plate], disable: [], tags: [fr, contact]}
  - {text: "l'assiette n'est plus un obstacle", active: [plate], enable: [], disable: [plate], tags: [fr, obstacle]}
  - {text: "active la collision pour la conserve", enable: [soup can], disable: [], tags: [fr, frame]}
  # --- it ---
  - {text: "aggiungi la collisione per il martello", enable: [hammer], disable: [], tags: [it, frame]}
  - {text: "disattiva la collisione per la mela", active: [apple], enable: [], disable: [apple], tags: [it, frame]}
  - {text: "niente più collisioni per il piatto", active: [plate], enable: [], disable: [plate], tags: [it, frame]}
  - {text: "aggiungi la lattina di zuppa come ostacolo", enable: [soup can], disable: [], tags: [it, obstacle]}
  - {text: "non urtare il bicchiere", enable: [glass], disable: [], tags: [it, contact]}
  - {text: "stai lontano dal telecomando", enable: [remote], disable: [], tags: [it, distance]}
  - {text: "puoi toccare il quaderno adesso", active: [notebook], enable: [], disable: [notebook], tags: [it, permit]}
  - {text: "evita il martello ma non la mela", active: [apple], enable: [hammer], disable: [apple], tags: [it, compound]}
  - {text: "evita l'attrezzo", objects: names, enable: [hammer], disable: [], tags: [it, names]}
  - {text: "evita il frutto verde", objects: names, enable: [apple], disable: [], tags: [it, names]}
  - {text: "togli l'asciugamano", objects: names, active: [towel], enable: [], disable: [towel], tags: [it, names]}
  - {text: "evita la lampada e il bicchiere", objects: names, enable: [lamp, glass], disable: [], tags: [it, names, compound]}
  - {text: "non colpire il piatto", enable: [plate], disable: [], tags: [it, contact]}
  - {text: "il piatto non è più un ostacolo", active: [plate], enable: [], disable: [plate], tags: [it, obstacle]}
  - {text: "attiva la collisione per la lattina", enable: [soup can], disable: [], tags: [it, frame]}
  # --- session 3: Whisper writes a list as sentences ("Evita la caja amarilla. El plátano."):
  # a sentence without a verb continues the previous verb's list (multi-word names first) ---
  - {text: "Evita la lata de sopa. El martillo.", enable: [soup can, hammer], disable: [], tags: [es, transcript, compound]}
  - {text: "Quita el plato blanco. La manzana.", active: [plate, apple], enable: [], disable: [plate, apple], tags: [es, transcript, compound]}
  - {text: "Évite la boîte de soupe. Le marteau.", enable: [soup can, hammer], disable: [], tags: [fr, transcript, compound]}
  - {text: "Evita il piatto bianco. La mela.", enable: [plate, apple], disable: [], tags: [it, transcript, compound]}
  - {text: "Avoid the soup can. The hammer.", enable: [soup can, hammer], disable: [], tags: [en, transcript, compound]}
  - {text: "Evita el martillo. Quita la manzana.", active: [apple], enable: [hammer], disable: [apple], tags: [es, transcript, compound]}
