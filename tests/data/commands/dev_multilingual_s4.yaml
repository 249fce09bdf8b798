# DEVELOPMENT cases for the es/fr/it grammar, session 4 (issue 17): written before any parser
# change of this session, new objects (none of eval.yaml's or dev_multilingual.yaml's) and verb
# frames the earlier dev set lacks (take care with, forget, don't go near, dodge, bump into,
# treat as an obstacle, remove the collision of, plurals). Expected sets written from each
# command's intent. Used to find failure kinds; the frozen eval set stays eval.yaml.
objects:
  - {name: scissors, description: pair of steel scissors}
  - {name: sponge, description: yellow kitchen sponge}
  - {name: bucket, description: blue plastic bucket}
  - {name: phone, description: mobile phone}
  - {name: keyboard, description: computer keyboard}
  - {name: candle, description: white wax candle}
  - {name: water bottle, description: bottle of water}
cases:
  # --- es ---
  - {text: "ten cuidado con las tijeras", enable: [scissors], disable: [], tags: [es, care]}
  - {text: "cuidado con el cubo", enable: [bucket], disable: [], tags: [es, care]}
  - {text: "ya no evites la esponja", active: [sponge], enable: [], disable: [sponge], tags: [es, negation]}
  - {text: "olvida el teléfono", active: [phone], enable: [], disable: [phone], tags: [es, forget]}
  - {text: "no te acerques al teclado", enable: [keyboard], disable: [], tags: [es, distance]}
  - {text: "evita las tijeras y la vela", enable: [scissors, candle], disable: [], tags: [es, compound]}
  - {text: "deja de esquivar el cubo", active: [bucket], enable: [], disable: [bucket], tags: [es, stop]}
  - {text: "puedes chocar con la esponja", active: [sponge], enable: [], disable: [sponge], tags: [es, permit]}
  - {text: "evita la botella de agua pero puedes tocar el teléfono", active: [phone], enable: [water bottle], disable: [phone], tags: [es, compound]}
  - {text: "esquiva la vela", enable: [candle], disable: [], tags: [es, dodge]}
  - {text: "añade el teclado como obstáculo", enable: [keyboard], disable: [], tags: [es, obstacle]}
  - {text: "elimina la colisión del cubo", active: [bucket], enable: [], disable: [bucket], tags: [es, frame]}
  - {text: "trata la esponja como un obstáculo", enable: [sponge], disable: [], tags: [es, obstacle]}
  # --- fr ---
  - {text: "fais attention aux ciseaux", enable: [scissors], disable: [], tags: [fr, care]}
  - {text: "attention au seau", enable: [bucket], disable: [], tags: [fr, care]}
  - {text: "n'évite plus l'éponge", active: [sponge], enable: [], disable: [sponge], tags: [fr, negation]}
  - {text: "oublie le téléphone", active: [phone], enable: [], disable: [phone], tags: [fr, forget]}
  - {text: "ne t'approche pas du clavier", enable: [keyboard], disable: [], tags: [fr, distance]}
  - {text: "évite les ciseaux et la bougie", enable: [scissors, candle], disable: [], tags: [fr, compound]}
  - {text: "arrête d'esquiver le seau", active: [bucket], enable: [], disable: [bucket], tags: [fr, stop]}
  - {text: "tu peux heurter l'éponge", active: [sponge], enable: [], disable: [sponge], tags: [fr, permit]}
  - {text: "évite la bouteille d'eau mais tu peux toucher le téléphone", active: [phone], enable: [water bottle], disable: [phone], tags: [fr, compound]}
  - {text: "contourne la bougie", enable: [candle], disable: [], tags: [fr, dodge]}
  - {text: "ajoute le clavier comme obstacle", enable: [keyboard], disable: [], tags: [fr, obstacle]}
  - {text: "supprime la collision du seau", active: [bucket], enable: [], disable: [bucket], tags: [fr, frame]}
  - {text: "traite l'éponge comme un obstacle", enable: [sponge], disable: [], tags: [fr, obstacle]}
  # --- it ---
  - {text: "fai attenzione alle forbici", enable: [scissors], disable: [], tags: [it, care]}
  - {text: "attenzione al secchio", enable: [bucket], disable: [], tags: [it, care]}
  - {text: "non evitare più la spugna", active: [sponge], enable: [], disable: [sponge], tags: [it, negation]}
  - {text: "dimentica il telefono", active: [phone], enable: [], disable: [phone], tags: [it, forget]}
  - {text: "non avvicinarti alla tastiera", enable: [keyboard], disable: [], tags: [it, distance]}
  - {text: "evita le forbici e la candela", enable: [scissors, candle], disable: [], tags: [it, compound]}
  - {text: "smetti di schivare il secchio", active: [bucket], enable: [], disable: [bucket], tags: [it, stop]}
  - {text: "puoi urtare la spugna", active: [sponge], enable: [], disable: [sponge], tags: [it, permit]}
  - {text: "evita la bottiglia d'acqua ma puoi toccare il telefono", active: [phone], enable: [water bottle], disable: [phone], tags: [it, compound]}
  - {text: "aggira la candela", enable: [candle], disable: [], tags: [it, dodge]}
  - {text: "aggiungi la tastiera come ostacolo", enable: [keyboard], disable: [], tags: [it, obstacle]}
  - {text: "rimuovi la collisione del secchio", active: [bucket], enable: [], disable: [bucket], tags: [it, frame]}
  - {text: "tratta la spugna come un ostacolo", enable: [sponge], disable: [], tags: [it, obstacle]}
